/**
 * Values as the page's error messages show them. A message must never throw while it is being
 * built: String() throws for a null-prototype object (and one whose toString throws), and
 * JSON.stringify for a BigInt, so both fall back to the value's [object Type] tag.
 */

/** String(value), or the value's [object Type] tag where String() throws. */
export function safeString(value: unknown): string {
  try {
    return String(value);
  } catch {
    return Object.prototype.toString.call(value);
  }
}

/** JSON.stringify(value) where it gives text, else safeString(value) (undefined, symbols, BigInts, cycles). */
export function jsonOrString(value: unknown): string {
  try {
    return JSON.stringify(value) ?? safeString(value);
  } catch {
    return safeString(value);
  }
}
