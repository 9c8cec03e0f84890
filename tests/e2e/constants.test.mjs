// No module in www/js hard-codes the paper world's sizes or skill ids
// (issue 10): counts, names and layout come from the engine (`choices()`,
// `limits()`, the world view). Reads the code, comments left out; the help
// entries that describe the paper's world live in index.html, not here.
// No browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const JS = fileURLToPath(new URL('../../www/js/', import.meta.url));

/** The paper world's obvious constants, as code would spell them. */
const PAPER = [
  [/(?<![\w.])26(?![\w.])/, 'the paper\'s 26 choices'],
  [/\bQ\d+\b/, 'a choice named by number (Q9, Q25)'],
  [/\b5\s*[×x*]\s*3\b/, 'the 5 × 3 grid'],
  [/\b(?:0|10)\s*[–-]\s*14\b|\b0\s*[–-]\s*4\b/, 'the paper\'s cell numbers'],
  [/\b5\s*\*\s*ROW\b/, 'five primitive rows'],
  [/[<>]=?\s*5\b(?!\d)/, 'a comparison with the paper\'s 5 primitives'],
  [/===?\s*(?:9|10|11|25)\b/, 'a comparison with a paper skill id'],
  [/\[\s*9\s*,\s*10\b/, 'a list of paper skill ids'],
  [/(?:^|[{,]\s*)(?:6|7|9|10)\s*:/, 'a table keyed by paper skill ids'],
  [/\b(?:current|selected|skill|choice)\s*=\s*(?:9|10|11|25)\b/, 'a paper skill id as a default'],
  [/\b(?:value|start|cell)\s*[:=]\s*10\b/, 'the paper\'s start cell'],
];

/** The code of a module without its comments (strings keep their text). */
function code(src) {
  return src
    .replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' '))
    .split('\n')
    .map((line) => line.replace(/(^|\s)\/\/.*$/, '$1'));
}

function files(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((d) => (d.isDirectory() ? files(`${dir}${d.name}/`) : d.name.endsWith('.js') ? [`${dir}${d.name}`] : []));
}

test('no module in www/js hard-codes the paper world\'s sizes or skill ids', () => {
  const all = files(JS);
  assert.ok(all.length > 20, 'the modules were found');
  const found = [];
  for (const file of all) {
    code(readFileSync(file, 'utf8')).forEach((line, i) => {
      for (const [re, what] of PAPER) if (re.test(line)) found.push(`${file.slice(JS.length)}:${i + 1}: ${what}: ${line.trim()}`);
    });
  }
  assert.deepEqual(found, []);
});

test('the check finds what it looks for', () => {
  const hits = (src) => code(src).filter((l) => PAPER.some(([re]) => re.test(l))).length;
  assert.equal(hits("const DEFAULT = [9, 10, 11, 25];\nif (u < 5) x();\nconst t = 'Rows: choices Q0–Q25';\nctx.moveTo(LABEL, 5 * ROW);\nconst n = 26;\nconst C = { 6: 'a', 9: 'b' };\nthis.current = 9;\nel('input', { value: 10 });"), 8);
  assert.equal(hits("// Q25 in a comment\n/* 5 × 3 */\nconst a = 0.26, b = 260, c = 'http://x/26px';"), 0);
});
