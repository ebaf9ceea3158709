// Runs the Khronos glTF-Validator on a written file and, optionally, on the input it came from.
// Usage: node validate.mjs OUTPUT [INPUT]. Prints one line per error and, given the glTF INPUT,
// per UNUSED_OBJECT, in both cases only those the input did not already have: a write-back is not
// blamed for the input's own errors, but adds none. Errors are compared by code and pointer and
// counted; an UNUSED_OBJECT by its pointer or, for a mesh attribute, by the accessor it names (a
// mesh split off a shared one shares the input's unused UVs). A file written from OBJ has no
// input to compare with (its UVs without a texture are fine). Exits 1 when there is any, 2 when
// a file cannot be read.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

// The file's glTF JSON (GLB: its first chunk).
function gltfJson(bytes) {
  const glb = bytes.length >= 20 && String.fromCharCode(...bytes.subarray(0, 4)) === 'glTF';
  const length = glb ? new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true) : 0;
  return JSON.parse(Buffer.from(glb ? bytes.subarray(20, 20 + length) : bytes).toString());
}

async function report(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const folder = path.dirname(file);
  const result = await validator.validateBytes(bytes, {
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
  return { json: gltfJson(bytes), messages: result.issues.messages };
}

// The messages that count: every error and, given an input, every UNUSED_OBJECT.
const counted = (r, withInput) =>
  r.messages.filter((m) => m.severity === 0 || (withInput && m.code === 'UNUSED_OBJECT'));

// What a message is about: its code and pointer and, for a mesh attribute's UNUSED_OBJECT, also
// the accessor it names.
function keys(r, m) {
  const own = [`${m.code} ${m.pointer ?? ''}`];
  const attribute = m.code === 'UNUSED_OBJECT' && m.pointer?.match(/^\/meshes\/(\d+)\/primitives\/(\d+)\/attributes\/(\w+)$/);
  if (!attribute) return own;
  const [, mesh, primitive, name] = attribute;
  return [...own, `${m.code} ${name} accessor ${r.json.meshes[mesh].primitives[primitive].attributes[name]}`];
}

try {
  const [output, input] = process.argv.slice(2);
  const out = await report(output);
  const had = new Map();  // per key, how many times the input has it
  if (input) {
    const r = await report(input);
    for (const m of counted(r, true)) for (const k of keys(r, m)) had.set(k, (had.get(k) ?? 0) + 1);
  }
  let bad = 0;
  for (const m of counted(out, Boolean(input))) {
    const [k, ...also] = keys(out, m);
    const left = had.get(k) ?? 0;
    if (m.severity === 0) had.set(k, left - 1);  // an error only as often as the input has it
    if (left > 0 || also.some((a) => had.has(a))) continue;
    ++bad;
    console.log(`${output}: ${m.code} ${m.pointer ?? ''} ${m.message}`);
  }
  process.exit(bad ? 1 : 0);
} catch (e) {
  console.log(`cannot validate: ${e}`);
  process.exit(2);
}
