// The hostile-link cases (issue "hostile input"), shared by hostile.test.mjs
// (the dev server) and site.test.mjs (site/ on a plain static server under
// a sub-path): script and HTML inside a link, as names the page shows or as
// text echoed by an error, garbage and a 1 MB hash. The page must say what
// was wrong as plain text, run nothing it was handed, and still play; its
// meta CSP refuses inline script.
import assert from 'node:assert/strict';
import { open, runSteps, shot, text, closePage } from './helpers.mjs';

const PAYLOAD = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>';

/** Links made by the page's own codec, so the hostile text is inside a well-formed link. */
async function makeLinks(page) {
  return page.evaluate(async (payload) => {
    const m = await import(new URL('pkg/nestedq.js', location.href).href);
    await m.default();
    const config = JSON.parse(m.presetJson('eq16'));
    const named = structuredClone(config);
    named.world.configurations[0].name = payload.slice(0, 32);
    named.world.configurations[1].name = '<b>World2</b>&amp;';
    named.phases[0].name = '<script>x</script>';
    named.preset = '<i onmouseover=alert(1)>';
    const unknown = { ...config, [payload]: 1 };
    // The codec refuses to encode an invalid configuration, so pack it by hand
    // the way a hand-edited link would be: deflate-raw + base64url.
    const bytes = new TextEncoder().encode(JSON.stringify(unknown));
    const stream = new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'));
    const packed = new Uint8Array(await new Response(stream).arrayBuffer());
    const b64 = btoa(String.fromCharCode(...packed)).replaceAll('+', '-').replaceAll('/', '_').replaceAll('=', '');
    return { named: '#' + m.encodeLink(JSON.stringify(named)), unknown: '#v1.' + b64 };
  }, PAYLOAD);
}

async function nothingRan(page) {
  return page.evaluate(() => ({
    pwned: window.__pwned,
    injected: document.querySelectorAll('img[onerror], body script:not([src]), [onmouseover]').length,
  }));
}

async function links(env) {
  const { page } = await open(env.browser, env.base);
  const made = await makeLinks(page);
  await closePage(page);
  return made;
}

/** HTML and script in names are shown as text and never run. `tag` prefixes the screenshots. */
export async function namesAreText(env, tag = '') {
  const { named } = await links(env);
  const { page, errors } = await open(env.browser, env.base + named);
  assert.ok(!(await page.locator('#message.error').isVisible()), 'a valid link opens without complaint');
  const config = JSON.parse(await page.evaluate(() => window.playground.experiment.handle.configJson()));
  assert.equal(config.world.configurations[1].name, '<b>World2</b>&amp;');
  assert.ok((await page.locator('body').innerText()).includes('<b>World2</b>&amp;'), 'the name appears literally');
  await runSteps(page, 2000);
  assert.deepEqual(await nothingRan(page), { pwned: undefined, injected: 0 });
  await shot(page, `${tag}hostile-names`);
  assert.deepEqual(errors, []);
  await closePage(page);
}

/** Hostile text echoed by an error, garbage and a 1 MB hash: a message, nothing runs, the page still plays. */
export async function badHashesAreText(env, tag = '') {
  const { unknown } = await links(env);
  const cases = {
    'unknown field named with HTML': [unknown, /unknown field/],
    garbage: ['#%00%FF%FE<script>window.__pwned=3</script>', /^This link could not be opened: link: /],
    'script as the payload': ['#v1.<script>window.__pwned=4</script>', /not valid base64/],
    '1 MB hash': ['#v1.' + 'A'.repeat(1 << 20), /at most 65536 are accepted/],
  };
  for (const [name, [hash, pattern]] of Object.entries(cases)) {
    const { page, errors } = await open(env.browser, env.base + hash);
    assert.ok(await page.locator('#message.error').isVisible(), `${name}: the message is visible`);
    const msg = await text(page, '#message-text');
    assert.match(msg, pattern, name);
    assert.match(msg, /Showing the default eq16 experiment instead/, name);
    if (name.startsWith('unknown')) {
      assert.ok(msg.includes('<img src=x onerror='), 'the hostile text is shown as text');
      await shot(page, `${tag}hostile-error`);
    }
    await runSteps(page, 1000);
    assert.deepEqual(await nothingRan(page), { pwned: undefined, injected: 0 }, name);
    assert.deepEqual(errors, [], name);
    await closePage(page);
  }
}

/**
 * The page's own policy: a meta first in <head>, script-src 'self'
 * 'wasm-unsafe-eval' and worker-src 'self', no unsafe-inline, no eval and
 * nothing a meta cannot carry; a script the page itself adds inline is
 * refused. Returns the policy.
 */
export async function metaPolicyHolds(page) {
  const first = await page.evaluate(() => document.head.firstElementChild.outerHTML);
  assert.match(first, /^<meta http-equiv="Content-Security-Policy"/);
  const policy = await page.$eval('meta[http-equiv="Content-Security-Policy"]', (m) => m.getAttribute('content'));
  assert.match(policy, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(policy, /worker-src 'self'/);
  assert.doesNotMatch(policy, /unsafe-inline|'unsafe-eval'|frame-ancestors/);
  const refused = await page.evaluate(() => new Promise((ok) => {
    window.__inline = false;
    document.addEventListener('securitypolicyviolation', (ev) => ok({ ran: window.__inline, directive: ev.effectiveDirective }), { once: true });
    const s = document.createElement('script');
    s.textContent = 'window.__inline = true';
    document.body.append(s);
    setTimeout(() => ok({ ran: window.__inline, directive: null }), 1000);
  }));
  assert.deepEqual(refused, { ran: false, directive: 'script-src-elem' }, 'inline script was refused by the policy');
  return policy;
}
