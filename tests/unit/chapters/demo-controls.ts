// Read from a demo's source: its sliders' and radio groups' link keys with their initial values
// as link text, for checking that a figure exercise's answers start where the figure starts.
import { slug } from '../../../src/gl/link';

export function controls(code: string): Map<string, string> {
  const out = new Map<string, string>();
  for (const m of code.matchAll(/demo\.(?:slider|radio)(?:<[^>]*>)?\(\{([\s\S]*?)\}\);/g)) {
    const label = /label: '([^']+)'/.exec(m[1]!)?.[1];
    const value = /value: (-?[\d.]+|'[^']*')/.exec(m[1]!)?.[1];
    if (label && value) out.set(slug(label), value.replace(/'/g, ''));
  }
  return out;
}
