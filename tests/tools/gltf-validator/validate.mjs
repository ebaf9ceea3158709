// Runs the Khronos glTF-Validator on a written file and, optionally, on the input it came from.
// Usage: node validate.mjs OUTPUT [INPUT]. Prints one line per error and, given the glTF INPUT,
// per UNUSED_OBJECT, in both cases only those the input did not already have (by code and
// pointer, counted): a write-back is not blamed for the input's own errors, but adds none. A file
// written from OBJ has no input to compare with (its UVs without a texture are fine). Exits 1
// when there is any, 2 when a file cannot be read.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

async function report(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const folder = path.dirname(file);
  return validator.validateBytes(bytes, {
    uri: file,
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(fs.readFileSync(path.resolve(folder, decodeURIComponent(uri)))));
        } catch (e) {
          reject(e.toString());
        }
      }),
  });
}

// The messages that count: every error and, given an input, every UNUSED_OBJECT.
const counted = (r, withInput) =>
  r.issues.messages.filter((m) => m.severity === 0 || (withInput && m.code === 'UNUSED_OBJECT'));
const key = (m) => `${m.code} ${m.pointer ?? ''}`;

try {
  const [output, input] = process.argv.slice(2);
  const fresh = counted(await report(output), Boolean(input));
  const had = new Map();  // per code and pointer, how many the input has
  if (input) for (const m of counted(await report(input), true)) had.set(key(m), (had.get(key(m)) ?? 0) + 1);
  let bad = 0;
  for (const m of fresh) {
    const left = had.get(key(m)) ?? 0;
    had.set(key(m), left - 1);
    if (left > 0) continue;
    ++bad;
    console.log(`${output}: ${m.code} ${m.pointer ?? ''} ${m.message}`);
  }
  process.exit(bad ? 1 : 0);
} catch (e) {
  console.log(`cannot validate: ${e}`);
  process.exit(2);
}
