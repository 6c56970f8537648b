// Generates public/textures/haus.png, the bundled texture image of 8.2: a 128 x 128 picture of
// a house under a sky, deliberately not symmetric, so a flipped or mirrored texture is seen at
// once. Run: node src/chapters/ch8/make-texture.mjs  (writes the file; no dependencies).
import { writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';

const N = 128;
const rgb = new Uint8Array(N * N * 3);

function pixel(x, y) {            // y = 0 is the TOP row of the image
  const v = y / (N - 1);
  // Sun in the upper left.
  if ((x - 28) ** 2 + (y - 26) ** 2 < 13 ** 2) return [255, 214, 40];
  // House: walls, roof, door, window.
  const wall = x >= 56 && x < 112 && y >= 64 && y < 108;
  const roof = y >= 34 && y < 64 && Math.abs(x - 84) <= (y - 34) * 1.05;
  if (x >= 90 && x < 102 && y >= 84 && y < 108) return [90, 50, 20];            // door
  if (x >= 64 && x < 80 && y >= 72 && y < 86) {
    return (x === 71 || x === 72 || y === 78 || y === 79) ? [250, 250, 250] : [80, 160, 230];   // window
  }
  if (wall) return [230, 220, 190];
  if (roof) return [190, 40, 30];
  if (y >= 108) return [40 + ((x * 7 + y * 3) % 17), 140 + ((x * 5) % 23), 50];   // grass
  return [Math.round(110 + 100 * v), Math.round(170 + 60 * v), 245];             // sky
}

for (let y = 0; y < N; y++) for (let x = 0; x < N; x++) rgb.set(pixel(x, y), (y * N + x) * 3);

const raw = Buffer.alloc(N * (N * 3 + 1));
for (let y = 0; y < N; y++) {
  raw[y * (N * 3 + 1)] = 0;       // filter type None
  Buffer.from(rgb.buffer, y * N * 3, N * 3).copy(raw, y * (N * 3 + 1) + 1);
}

const crcTable = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const len = Buffer.alloc(4);
  len.writeUInt32BE(data.length);
  const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(body));
  return Buffer.concat([len, body, crc]);
}
const header = Buffer.alloc(13);
header.writeUInt32BE(N, 0);
header.writeUInt32BE(N, 4);
header[8] = 8;                     // bit depth
header[9] = 2;                     // colour type RGB
const png = Buffer.concat([
  Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
  chunk('IHDR', header),
  chunk('IDAT', deflateSync(raw, { level: 9 })),
  chunk('IEND', Buffer.alloc(0)),
]);
const out = new URL('../../../public/textures/haus.png', import.meta.url);
writeFileSync(out, png);
console.log(`wrote ${out.pathname} (${png.length} bytes)`);
