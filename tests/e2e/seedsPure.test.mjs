// The Seeds panel's pure modules, in Node without a browser: quartiles and
// bands over seeds, the near-optimum share, the CSV and JSON-lines writers,
// the `&seeds=` parameter and the stale key.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { quartiles, band, nearOptimum } from '../../www/js/seeds/bands.js';
import { csv, jsonLines, shapeText } from '../../www/js/seeds/exportRows.js';
import { seedsParam, seedsSuffix } from '../../www/js/seeds/linkParam.js';
import { experimentKey } from '../../www/js/seeds/results.js';

test('quartiles interpolate between ranks and skip missing values', () => {
  assert.deepEqual(quartiles([4, 1, 3, 2]), { q1: 1.75, median: 2.5, q3: 3.25 });
  assert.deepEqual(quartiles([5, null, NaN]), { q1: 5, median: 5, q3: 5 });
  assert.equal(quartiles([null]), null);
});

test('a band is pointwise over curves that share their x values', () => {
  const b = band([[[10, 1], [20, null]], [[10, 3], [20, 4]], [[10, 2], [20, 6]]]);
  assert.deepEqual(b.x, [10, 20]);
  assert.deepEqual(b.median, [2, 5]);
  assert.deepEqual([b.q1[0], b.q3[0]], [1.5, 2.5]);
  assert.deepEqual(band([]), { x: [], q1: [], median: [], q3: [] });
});

test('the near-optimum share counts the seeds the engine judged near, null where no optimum is known', () => {
  const rows = [
    { greedy: [{ step: 5, greedy: -0.3, optimum: -0.2, near: false }, { step: 10, greedy: -0.22, optimum: -0.2, near: true }] },
    { greedy: [{ step: 5, greedy: -0.24, optimum: -0.2, near: true }, { step: 10, greedy: -0.19, optimum: -0.2, near: true }] },
  ];
  assert.deepEqual(nearOptimum(rows), { x: [5, 10], share: [0.5, 1] });
  assert.deepEqual(nearOptimum([{ greedy: [{ step: 5, greedy: -1, optimum: null, near: null }] }]).share, [null]);
});

test('CSV quotes what it must and lists every trace; JSON lines are the engine\'s lines by index', () => {
  const row = (seed, index, shapes) => ({
    seed,
    line: JSON.stringify({ index, seed, checksum: `c${seed}` }),
    record: { index, seed, reward_per_step: -0.5, greedy_reward_per_step: -0.25, optimum_reward_per_step: null, checksum: `c${seed}` },
    shapes,
  });
  const a = row(3, 1, [{ trace: 'Q9 A,"B"', sequence: 'Q11 Q25', reached: true }]);
  const b = row(2, 0, [{ trace: 'Q9 A,"B"', sequence: '', reached: false }]);
  assert.equal(csv([b, a]), 'seed,reward_per_step,greedy_reward_per_step,optimum_reward_per_step,"Q9 A,""B""",checksum\n'
    + '2,-0.5,-0.25,,(none) (not reached),c2\n3,-0.5,-0.25,,Q11 Q25,c3\n');
  assert.equal(jsonLines([a, b]), `${b.line}\n${a.line}\n`);
  assert.equal(shapeText({ sequence: 'Q1 Q2 Q3', reached: true }, 2), 'Q1 Q2 … (3 calls)');
});

test('&seeds= rides after the link; the stale key ignores the seed only', () => {
  assert.equal(seedsParam('#v1.abc~0.1.0&seeds=8'), '8');
  assert.equal(seedsParam('#v1.abc&x=1&seeds=x%20y'), 'x y');
  assert.equal(seedsParam('#v1.abc'), null);
  assert.equal(seedsParam('#v1.abc&seeds=%E0%'), '%E0%', 'a malformed escape does not throw');
  assert.equal(seedsSuffix(12), '&seeds=12');
  const c = { seed: 1, learner: { eta_q: 0.1 } };
  assert.equal(experimentKey(c), experimentKey({ ...c, seed: 99 }));
  assert.notEqual(experimentKey(c), experimentKey({ ...c, learner: { eta_q: 0.2 } }));
});
