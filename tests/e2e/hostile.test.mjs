// Hostile links on the dev server (the cases: hostileCases.mjs; site/ on a
// static host: site.test.mjs), and the dev server's CSP header: the page's
// meta policy plus framing protection.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, closePage } from './helpers.mjs';
import { namesAreText, badHashesAreText, metaPolicyHolds } from './hostileCases.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('HTML and script in names are shown as text and never run', () => namesAreText(env));

test('hostile text echoed by an error, garbage and a 1 MB hash: message, nothing runs, still plays', () => badHashesAreText(env));

test('the page is served with a CSP that forbids inline script and eval', async () => {
  const { page } = await open(env.browser, env.base);
  const response = await page.request.get(env.base);
  const csp = response.headers()['content-security-policy'];
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.doesNotMatch(csp, /unsafe-inline|'unsafe-eval'/);
  // The page carries the same policy in a meta first in <head> (for static
  // hosts, which send no header); the header adds only frame-ancestors.
  const policy = await metaPolicyHolds(page);
  assert.equal(csp, `${policy}; frame-ancestors 'none'`);
  await closePage(page);
});
