// The page's one boundary (www/js/views/README.md): views reach the engine
// only through the Experiment, so no module under www/js/views imports the
// wasm package or touches the handle, nor fires the Experiment's events;
// among the other modules only experiment.js holds the handle and imports
// the package (main.js imports just its init). Read from the files, no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const JS = fileURLToPath(new URL('../../www/js/', import.meta.url));

const PKG = /['"`](?:\.{1,2}\/)+pkg\//; // an import of www/pkg/, static or dynamic
const HANDLE = /\.handle\b|\[\s*['"`]handle['"`]\s*\]/;
const DISPATCH = /\b(?:exp|experiment)\s*\.\s*dispatchEvent\b/;

/** "file:line: text" for every line of the .js files in `dir` matching `re`. */
function offending(dir, re, allowed = () => false) {
  const found = [];
  for (const name of readdirSync(dir).filter((n) => n.endsWith('.js')).sort()) {
    readFileSync(dir + name, 'utf8').split('\n').forEach((line, i) => {
      if (re.test(line) && !allowed(name, line)) found.push(`${dir.slice(JS.length - 'www/js/'.length)}${name}:${i + 1}: ${line.trim()}`);
    });
  }
  return found;
}

test('no view imports pkg/, touches the handle or dispatches the experiment\'s events', () => {
  const views = JS + 'views/';
  assert.ok(readdirSync(views).filter((n) => n.endsWith('.js')).length > 10, 'the views were found');
  assert.deepEqual([
    ...offending(views, PKG).map((f) => `imports pkg/: ${f}`),
    ...offending(views, HANDLE).map((f) => `uses the handle: ${f}`),
    ...offending(views, DISPATCH).map((f) => `dispatches on the experiment: ${f}`),
  ], []);
});

test('outside the views, only experiment.js uses the handle and the package (main.js its init, engineModule.js the compiled module)', () => {
  const initOnly = (name, line) => name === 'main.js' && /^import init from ['"]\.\.\/pkg\/nestedq\.js['"];$/.test(line.trim());
  // engineModule.js compiles the engine's .wasm for the page and the Seeds workers: no handle, no glue.
  const compileOnly = (name, line) => name === 'engineModule.js' && /new URL\('\.\.\/pkg\/nestedq_bg\.wasm', import\.meta\.url\)/.test(line);
  assert.deepEqual([
    ...offending(JS, PKG, (name, line) => name === 'experiment.js' || initOnly(name, line) || compileOnly(name, line)).map((f) => `imports pkg/: ${f}`),
    ...offending(JS, HANDLE, (name) => name === 'experiment.js').map((f) => `uses the handle: ${f}`),
    ...offending(JS, DISPATCH).map((f) => `dispatches on the experiment: ${f}`),
  ], []);
});
