// The page of `cgspec gallery`, in headless Chromium (Debian's package, driven by
// playwright-core). `make test-gallery` makes the input: GALLERY, a page rendered with the
// Python reference and a student renderer whose bump gradient has bu and bv swapped.
// It checks the page loads offline, every picture decodes, the reference's own column says
// "same", and the student's difference is drawn where the numbers say it is.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const PAGE = resolve(process.env.GALLERY ?? 'index.html');
const SCREENSHOT = process.env.SCREENSHOT ? resolve(process.env.SCREENSHOT) : null;
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

test('the gallery page loads offline and shows the student difference', async () => {
  const browser = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'cgspec-chromium-')), {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1280, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const page = browser.pages()[0] ?? await browser.newPage();
    const requests = [];
    page.on('request', (req) => requests.push(req.url()));
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(pathToFileURL(PAGE).href, { waitUntil: 'load' });
    assert.match(await page.title(), /cgspec gallery/);
    assert.deepEqual(requests.filter((u) => !u.startsWith('file://') && !u.startsWith('data:')), []);
    assert.deepEqual(errors, []);

    const sections = await page.locator('section.scene').count();
    assert.ok(sections >= 1);
    // every picture decoded (data: URIs, no files needed)
    const sizes = await page.locator('img').evaluateAll((imgs) => imgs.map((i) => [i.complete, i.naturalWidth]));
    assert.ok(sizes.length >= 3 * sections);
    for (const [complete, w] of sizes) { assert.ok(complete && w > 0); }

    // the reference against itself: no difference; the student: pixels differ, and the
    // heat map has non-black pixels exactly as many as the count says
    const ref = page.locator("figure.diff[data-impl='python']").first();
    assert.equal(await ref.getAttribute('data-differing'), '0');
    const diff = page.locator("figure.diff[data-impl='student']").first();
    const differing = Number(await diff.getAttribute('data-differing'));
    assert.ok(differing > 0);
    assert.match(await diff.textContent(), /tolerant: fail/);
    assert.match(await diff.textContent(), /worst \d+ at column \d+, row \d+/);
    const lit = await diff.locator('img').evaluate((img) => {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] || d[i + 1] || d[i + 2]) n++;
      return n;
    });
    assert.equal(lit, differing);
    if (SCREENSHOT) await page.screenshot({ path: SCREENSHOT, fullPage: true });
  } finally {
    await browser.close();
  }
});
