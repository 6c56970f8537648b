/**
 * Fired on the window by the page shell right before it copies every figure's canvas into a
 * printable image; the GL host then draws each demo that has no current picture yet. A named
 * event of our own, since the order of two `beforeprint` listeners cannot be relied on.
 */
export const beforeSnapshotEvent = 'figures-before-snapshot';
