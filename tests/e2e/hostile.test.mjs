// Hostile links (issue "hostile input"): script and HTML inside a link, as
// names the page shows or as text echoed by an error, garbage and a 1 MB hash.
// The page must say what was wrong as plain text, run nothing it was handed,
// and still play; its CSP forbids inline script and eval.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, shot, text } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const PAYLOAD = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>';

/** Links made by the page's own codec, so the hostile text is inside a well-formed link. */
async function makeLinks(page) {
  return page.evaluate(async (payload) => {
    const m = await import('/pkg/nestedq.js');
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

test('HTML and script in names are shown as text and never run', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const links = await makeLinks(p0);
  await p0.context().close();

  const { page, errors } = await open(env.browser, env.base + links.named);
  assert.ok(!(await page.locator('#message.error').isVisible()), 'a valid link opens without complaint');
  const config = JSON.parse(await page.evaluate(() => window.playground.experiment.handle.configJson()));
  assert.equal(config.world.configurations[1].name, '<b>World2</b>&amp;');
  assert.ok((await page.locator('body').innerText()).includes('<b>World2</b>&amp;'), 'the name appears literally');
  await runSteps(page, 2000);
  assert.deepEqual(await nothingRan(page), { pwned: undefined, injected: 0 });
  await shot(page, 'hostile-names');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('hostile text echoed by an error, garbage and a 1 MB hash: message, nothing runs, still plays', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const links = await makeLinks(p0);
  await p0.context().close();
  const cases = {
    'unknown field named with HTML': [links.unknown, /unknown field/],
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
      await shot(page, 'hostile-error');
    }
    await runSteps(page, 1000);
    assert.deepEqual(await nothingRan(page), { pwned: undefined, injected: 0 }, name);
    assert.deepEqual(errors, [], name);
    await page.context().close();
  }
});

test('the page is served with a CSP that forbids inline script and eval', async () => {
  const { page } = await open(env.browser, env.base);
  const response = await page.request.get(env.base);
  const csp = response.headers()['content-security-policy'];
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.doesNotMatch(csp, /unsafe-inline|'unsafe-eval'/);
  // The page carries the same policy in a meta first in <head> (for static
  // hosts, which send no header); the header adds only frame-ancestors.
  const first = await page.evaluate(() => document.head.firstElementChild.outerHTML);
  assert.match(first, /^<meta http-equiv="Content-Security-Policy"/);
  const policy = await page.$eval('meta[http-equiv="Content-Security-Policy"]', (m) => m.getAttribute('content'));
  assert.match(policy, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(policy, /worker-src 'self'/);
  assert.doesNotMatch(policy, /unsafe-inline|'unsafe-eval'|frame-ancestors/);
  assert.equal(csp, `${policy}; frame-ancestors 'none'`);
  // A script the page itself adds inline is refused by the policy.
  const ran = await page.evaluate(() => new Promise((ok) => {
    window.__inline = false;
    document.addEventListener('securitypolicyviolation', () => ok(window.__inline), { once: true });
    const s = document.createElement('script');
    s.textContent = 'window.__inline = true';
    document.body.append(s);
    setTimeout(() => ok(window.__inline), 1000);
  }));
  assert.equal(ran, false, 'inline script did not run');
  await page.context().close();
});
