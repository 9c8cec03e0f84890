// Every view for every world (issue 10): links of 8 × 8, 7 × 2 and 1 × 1
// worlds, of the `rooms` preset (8 × 8 with walls) and of `four-rooms`
// (11 × 11, 132 choices), made by the engine, opened and trained 200 k steps. What is drawn
// is checked without depending on what was learned: no two skill boxes of
// the structure graph overlap (also with every choice shown), every choice
// can be picked in the skill plot and has a heatmap row, the other pickers
// offer every choice, no text names another grid (or a choice or cell the
// world lacks) outside the help entries marked "paper's world", and the
// policy map has the grid's shape. Screenshots of every view at 8 × 8.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, shot, text, presetConfig, linkFor, worldOf, ARTIFACTS, closePage } from './helpers.mjs';

let env;
let eq16;
before(async () => {
  env = await start();
  const { page } = await open(env.browser, env.base);
  eq16 = await presetConfig(page, 'eq16');
  await closePage(page);
});
after(async () => { await env.close(); });

/** The boxes of the structure graph as [id, left, top, right, bottom]. */
const boxes = (page) => page.$$eval('#structure [data-choice]', (nodes) => nodes.map((n) => {
  const r = n.getBoundingClientRect();
  return [Number(n.dataset.choice), r.left, r.top, r.right, r.bottom];
}));

/** Every pair of boxes that overlap by more than a hair. */
function overlaps(list) {
  const found = [];
  for (let i = 0; i < list.length; i++) {
    for (let j = i + 1; j < list.length; j++) {
      const [a, b] = [list[i], list[j]];
      const w = Math.min(a[3], b[3]) - Math.max(a[1], b[1]);
      const h = Math.min(a[4], b[4]) - Math.max(a[2], b[2]);
      if (w > 0.5 && h > 0.5) found.push(`Q${a[0]} and Q${b[0]}`);
    }
  }
  return found;
}

/**
 * Everything the page says in words — rendered text with every picker
 * unfolded, titles, labels, placeholders and SVG tooltips — except the help
 * entries marked as describing the paper's world.
 */
function pageWords(page) {
  return page.evaluate(() => {
    const folded = [...document.querySelectorAll('details:not([open])')];
    for (const d of folded) d.open = true;
    const paper = [...document.querySelectorAll('.paper')];
    for (const p of paper) p.hidden = true;
    const outside = (e) => !e.closest('.paper');
    const words = [
      document.body.innerText,
      ...[...document.querySelectorAll('[title], [aria-label], [placeholder]')].filter(outside)
        .flatMap((e) => [e.getAttribute('title'), e.getAttribute('aria-label'), e.getAttribute('placeholder')]),
      ...[...document.querySelectorAll('svg title')].map((t) => t.textContent),
    ].filter(Boolean).join('\n');
    for (const p of paper) p.hidden = false;
    for (const d of folded) d.open = false;
    return words;
  });
}

/** What the words say that does not fit a width × height world with n choices. */
function wrongWords(words, width, height, n) {
  const cells = width * height;
  const wrong = [];
  for (const m of words.matchAll(/(\d+)\s*×\s*(\d+)/g)) if (`${m[1]}×${m[2]}` !== `${width}×${height}`) wrong.push(m[0]);
  for (const m of words.matchAll(/\bQ(\d+)\b/g)) if (Number(m[1]) >= n) wrong.push(m[0]);
  for (const m of words.matchAll(/\b(?:cells?|positions?|location)\s+(\d+)(?:\s*[–-]\s*(\d+))?/gi)) {
    if (Number(m[2] ?? m[1]) >= cells) wrong.push(m[0]);
  }
  return [...new Set(wrong)];
}

async function openWorld(width, height, preset) {
  const { page: p0 } = await open(env.browser, env.base);
  const hash = await linkFor(p0, preset ? await presetConfig(p0, preset) : worldOf(eq16, width, height));
  await closePage(p0);
  const opened = await open(env.browser, env.base + hash);
  const view = await opened.page.evaluate(() => window.playground.experiment.handle.worldView());
  assert.deepEqual([view.width, view.height], [width, height], 'the link opens its world');
  assert.equal(await opened.page.locator('#message').isVisible(), false, 'no complaint');
  return opened;
}

// `rooms`: 8 × 8 with walls (its wall cells keep their position skills);
// `four-rooms`: more choices than two 64-bit words hold.
for (const [width, height, preset] of [[8, 8], [7, 2], [1, 1], [8, 8, 'rooms'], [11, 11, 'four-rooms'], [16, 16]]) {
  const name = preset ?? `${width}x${height}`;
  test(`a ${width} × ${height} world${preset ? ` (${preset})` : ''}: every view draws every choice, in this world's words`, async () => {
    const { page, errors } = await openWorld(width, height, preset);
    await runSteps(page, 200_000);
    const choices = await page.evaluate(() => window.playground.experiment.handle.choices());
    const n = choices.length;
    assert.equal(n, 11 + width * height, 'the engine numbers 5 primitives, 6 sensor skills and one per cell');
    assert.deepEqual(choices.map((c) => c.id), [...Array(n).keys()]);

    // Every view as trained, before the test picks anything (8 × 8 only).
    await page.waitForSelector('#structure [data-choice]');
    if (name === '8x8') {
      await shot(page, 'world-8x8');
      const cards = await page.$$eval('main > section.card', (cs) => cs.map((c) => c.className.split(' ').find((k) => k.endsWith('-card') && k !== 'editor-card') ?? c.querySelector('h2').id));
      for (let i = 0; i < cards.length; i++) {
        await page.locator('main > section.card').nth(i).screenshot({ path: `${ARTIFACTS}world-8x8-${cards[i].replace(/-card$|^h-/, '')}.png` });
      }
    }

    // The structure graph: boxes never overlap, drawn as used or all of them.
    const used = await boxes(page);
    assert.ok(used.length >= 1, 'the rollout uses some choice');
    assert.deepEqual(overlaps(used), [], 'no two boxes of the used choices overlap');
    await page.check('#structure-all');
    await page.waitForFunction((k) => document.querySelectorAll('#structure [data-choice]').length === k, n);
    const all = await boxes(page);
    assert.deepEqual(all.map((b) => b[0]).sort((a, b) => a - b), [...Array(n).keys()], 'with every choice shown, each has one box');
    assert.deepEqual(overlaps(all), [], 'no two boxes overlap with every choice shown');
    // A selected skill's edges stand out from the others.
    const skill = (await page.$$eval('#structure .node.skill[data-choice]', (ns) => ns.map((x) => Number(x.dataset.choice))))[0];
    await page.click(`#structure [data-choice="${skill}"]`);
    const edges = await page.$$eval('#structure .edge', (es) => es.map((e) => [e.dataset.parent, e.dataset.child, e.classList.contains('hl')]));
    for (const [p, c, hl] of edges) assert.equal(hl, p === String(skill) || c === String(skill), `edge ${p} → ${c}`);
    await page.waitForFunction((u) => document.querySelector('#trace-summary').textContent.startsWith(`Q${u} `), skill);

    // The skill plot: every choice can be picked, one at a time, and the group buttons pick a group.
    await page.locator('#skill-picks > summary').click();
    await page.locator('#skill-picks').getByRole('button', { name: 'none', exact: true }).click();
    // The first and the last by Playwright's own checks, every one in the
    // page (one round trip, not two per choice: 267 at 16 × 16).
    for (const u of [0, n - 1]) {
      const box = page.locator(`#skill-picks input[data-choice="${u}"]`);
      assert.ok(await box.isVisible(), `Q${u} is reachable in the skill plot`);
      await box.check();
    }
    const unreachable = await page.evaluate((k) => {
      const missing = [];
      for (let u = 0; u < k; u++) {
        const box = document.querySelector(`#skill-picks input[data-choice="${u}"]`);
        if (!box?.checkVisibility()) missing.push(u);
        else if (!box.checked) box.click();
      }
      return missing;
    }, n);
    assert.deepEqual(unreachable, [], 'every choice is reachable in the skill plot');
    await page.waitForFunction((k) => document.querySelectorAll('#skill-uplot .u-legend .u-series').length === k + 1, n);
    assert.match(await text(page, '#skill-picks > summary'), new RegExp(`^Plotted: all \\(${n} of ${n}\\)$`));
    await page.locator('#skill-picks').getByRole('button', { name: 'none', exact: true }).click();
    await page.click('#skill-picks [data-select-group="position"]');
    assert.equal(await page.locator('#skill-picks input[data-choice]:checked').count(), width * height, 'select group picks every position skill');
    await page.fill('#skill-picks .picker-filter', `Q${n - 1}`);
    assert.equal(await page.locator('#skill-picks .pick:visible').count(), 1, `the filter finds Q${n - 1} alone`);
    await page.fill('#skill-picks .picker-filter', '');
    await page.locator('#skill-picks > summary').click();

    // The heatmap: a row for every choice, in order, each answering hover.
    const rows = await page.$eval('#heatmap-canvas', (c) => c.dataset.rows);
    assert.equal(rows, [...Array(n).keys()].join(','));
    await page.locator('#heatmap-canvas').scrollIntoViewIfNeeded();
    const hb = await page.locator('#heatmap-canvas').boundingBox();
    // Rows of 11 px while they fit in about one screen; beyond, the position
    // skills' rows thinner (at least 3 px), the others still 11 px.
    const tops = (await page.$eval('#heatmap-canvas', (c) => c.dataset.rowTops)).split(',').map(Number);
    const heights = tops.map((t, u) => (u + 1 < n ? tops[u + 1] : hb.height) - t);
    const thin = choices.map((c, u) => [c, heights[u]]).filter(([c, h]) => ((c.group !== 'position' || n * 11 <= 720) ? h !== 11 : h < 3));
    assert.deepEqual(thin.map(([c, h]) => `${c.name} ${h} px`), [], 'row heights');
    const positions = choices.filter((c) => c.group === 'position').length;
    const tallest = n * 11 <= 720 ? n * 11 : Math.max(720, 11 * (n - positions) + 3 * positions);
    assert.ok(hb.height <= tallest, `the map is ${hb.height} px high, at most ${tallest}`);
    if (name === '16x16') await page.locator('#heatmap-canvas').screenshot({ path: `${ARTIFACTS}heatmap-16x16.png` });
    // Every row answers a pointer over it (dispatched in the page, one round
    // trip for all of them) ...
    const misses = await page.evaluate(({ tops, heights }) => {
      const c = document.querySelector('#heatmap-canvas');
      const tip = document.querySelector('#heatmap-tip');
      const r = c.getBoundingClientRect();
      const wrong = [];
      for (let u = 0; u < tops.length; u++) {
        const at = { clientX: r.left + r.width * 0.8, clientY: r.top + tops[u] + heights[u] / 2 };
        c.dispatchEvent(new PointerEvent('pointermove', { bubbles: true, pointerType: 'mouse', ...at }));
        if (!tip.textContent.startsWith(`Q${u} `)) wrong.push(`row ${u}: ${tip.textContent}`);
      }
      return wrong;
    }, { tops, heights });
    assert.deepEqual(misses, [], 'every heatmap row answers a pointer over it');
    // ... and the mouse itself: the first row, one in the middle (a thin
    // position row at 16 × 16) and the last.
    for (const u of [...new Set([0, n >> 1, n - 1])]) {
      // A map taller than the window (four-rooms: 132 rows) is scrolled to the row, as a user would.
      const at = await page.evaluate(({ top, h }) => {
        const c = document.querySelector('#heatmap-canvas');
        const y = () => c.getBoundingClientRect().top + top + h / 2;
        if (y() < 0 || y() > innerHeight) window.scrollBy(0, y() - innerHeight / 2);
        const r = c.getBoundingClientRect();
        return { x: r.left + r.width * 0.8, y: y() };
      }, { top: tops[u], h: heights[u] });
      await page.mouse.move(at.x, at.y);
      assert.match(await text(page, '#heatmap-tip'), new RegExp(`^Q${u} `), `heatmap row ${u}`);
    }

    // The other pickers offer every choice (the skill detail every skill).
    assert.equal(await page.locator('#heatmap-picks input[data-choice]').count(), n);
    assert.equal(await page.locator('#bu-picks input[data-choice]').count(), n);
    const skills = choices.filter((c) => !c.primitive);
    assert.equal(await page.locator('#detail-skill input[data-choice]').count(), skills.length);
    const lastSkill = skills[skills.length - 1];
    await page.locator('#detail-skill > summary').click();
    await page.locator(`#detail-skill input[data-choice="${lastSkill.id}"]`).check();
    await page.waitForFunction((s) => document.querySelector('#trace-summary').textContent.startsWith(s), `${lastSkill.name} ${lastSkill.description}`);
    await page.locator('#detail-skill > summary').click();
    assert.equal(await page.locator('#bu-chart rect[data-bar]').count(), n, 'a bar per choice');

    // The policy map and the world view have the grid's shape.
    for (const sel of ['#policy-canvas', '#world-canvas']) {
      const b = await page.locator(sel).boundingBox();
      assert.ok(Math.abs(b.width / b.height - width / height) < 0.02 * (width / height), `${sel} is ${b.width} × ${b.height}`);
    }

    // No words of another world.
    const words = await pageWords(page);
    assert.ok(words.includes(`${width} × ${height}`), 'the page names its grid');
    assert.deepEqual(wrongWords(words, width, height, n), [], 'no text names another grid, or a choice or cell this one lacks');

    assert.deepEqual(errors, []);
    await closePage(page);
  });
}
