// Runs the Khronos glTF-Validator on a written file and, optionally, on the input it came from.
// Usage: node validate.mjs OUTPUT [INPUT]. Prints one line per error and, given the glTF INPUT,
// per UNUSED_OBJECT the input did not already have (a file written from OBJ has no input to
// compare with: its UVs without a texture are fine); exits 1 when there is any, 2 when a file
// cannot be read.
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

const unused = (r) => new Set(r.issues.messages.filter((m) => m.code === 'UNUSED_OBJECT').map((m) => m.pointer));

try {
  const [output, input] = process.argv.slice(2);
  const out = await report(output);
  const had = input ? unused(await report(input)) : new Set();
  let bad = 0;
  for (const m of out.issues.messages) {
    const isError = m.severity === 0;
    const newUnused = input && m.code === 'UNUSED_OBJECT' && !had.has(m.pointer);
    if (!isError && !newUnused) continue;
    ++bad;
    console.log(`${output}: ${m.code} ${m.pointer ?? ''} ${m.message}`);
  }
  process.exit(bad ? 1 : 0);
} catch (e) {
  console.log(`cannot validate: ${e}`);
  process.exit(2);
}
