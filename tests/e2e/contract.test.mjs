// The page's one boundary (www/js/views/README.md): views reach the engine
// only through the Experiment, so no module under www/js/views imports the
// wasm package or touches the handle, nor fires the Experiment's events;
// among the other modules (www/js and its folders, seeds/ included) only
// experiment.js holds the handle and imports the package (main.js imports
// just its init, and the Seeds worker, which runs seeds apart from the page's
// Experiment, imports the engine itself). Read from the files, no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const JS = fileURLToPath(new URL('../../www/js/', import.meta.url));

const PKG = /['"`](?:\.{1,2}\/)+pkg\//; // an import of www/pkg/, static or dynamic
const HANDLE = /\.handle\b|\[\s*['"`]handle['"`]\s*\]/;
const DISPATCH = /\b(?:exp|experiment)\s*\.\s*dispatchEvent\b/;

/** The .js files under `dir` (a folder of www/js), every folder down, as paths from www/js/, sorted. */
function modules(dir, skip = []) {
  return readdirSync(dir, { recursive: true })
    .map((p) => (dir + p).slice(JS.length))
    .filter((p) => p.endsWith('.js') && !skip.some((s) => p.startsWith(s)))
    .sort();
}

/** "file:line: text" for every line of `files` (paths from www/js/) matching `re`, unless `allowed(file, line)`. */
function offending(files, re, allowed = () => false) {
  const found = [];
  for (const name of files) {
    readFileSync(JS + name, 'utf8').split('\n').forEach((line, i) => {
      if (re.test(line) && !allowed(name, line)) found.push(`www/js/${name}:${i + 1}: ${line.trim()}`);
    });
  }
  return found;
}

test('no view imports pkg/, touches the handle or dispatches the experiment\'s events', () => {
  const views = modules(JS + 'views/');
  assert.ok(views.length > 10, 'the views were found');
  assert.deepEqual([
    ...offending(views, PKG).map((f) => `imports pkg/: ${f}`),
    ...offending(views, HANDLE).map((f) => `uses the handle: ${f}`),
    ...offending(views, DISPATCH).map((f) => `dispatches on the experiment: ${f}`),
  ], []);
});

test('outside the views, only experiment.js uses the handle and the package (main.js its init, engineModule.js the compiled module, seeds/worker.js its engine)', () => {
  const others = modules(JS, ['views/']);
  assert.ok(others.includes('seeds/worker.js') && others.includes('experiment.js'), `the folders were walked: ${others}`);
  const initOnly = (name, line) => name === 'main.js' && /^import init from ['"]\.\.\/pkg\/nestedq\.js['"];$/.test(line.trim());
  // engineModule.js compiles the engine's .wasm for the page and the Seeds workers: no handle, no glue.
  const compileOnly = (name, line) => name === 'engineModule.js' && /new URL\('\.\.\/pkg\/nestedq_bg\.wasm', import\.meta\.url\)/.test(line);
  // The Seeds worker runs seeds in its own thread, apart from the page's
  // Experiment, so it imports the engine (its init and the seed runner) itself.
  const workerImport = (name, line) => name === 'seeds/worker.js' && /^import init, \{[\w\s,]+\} from ['"]\.\.\/\.\.\/pkg\/nestedq\.js['"];$/.test(line.trim());
  assert.deepEqual([
    ...offending(others, PKG, (name, line) => name === 'experiment.js' || initOnly(name, line) || compileOnly(name, line) || workerImport(name, line)).map((f) => `imports pkg/: ${f}`),
    ...offending(others, HANDLE, (name) => name === 'experiment.js').map((f) => `uses the handle: ${f}`),
    ...offending(others, DISPATCH).map((f) => `dispatches on the experiment: ${f}`),
  ], []);
});
