// The clip drawings of `cgspec report` (a failing clip case is drawn: the window, the input
// segment, the expected clipped part and the program's answer), in headless Chromium. Uses the
// RESULTS and REPORT of `make test-report` (a Cohen-Sutherland mutant that clips in the wrong
// order, beside the Python reference, which passes everything).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const RESULTS = resolve(process.env.RESULTS ?? 'results.json');
const REPORT = resolve(process.env.REPORT ?? 'report.html');
const SCREENSHOT = process.env.SCREENSHOT ? resolve(process.env.SCREENSHOT) : null;
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

const doc = JSON.parse(readFileSync(RESULTS, 'utf8'));
const finite = (p) => Array.isArray(p) && p.length === 2 && p.every((c) => typeof c === 'number' && Math.abs(c) < 1e300);
const both = doc.records.filter((r) => r.outcome === 'fail' && r.op === 'clip.cohen_sutherland'
  && r.expect?.accepted && r.got?.accepted && finite(r.expect.p0) && finite(r.got.p0)
  && Object.values(r.args.window).every((c) => Math.abs(c) < 1e300));

test('a failing clip case is drawn, a passing one is not', async () => {
  assert.ok(both.length > 0, 'the results need a failing case with both answers accepted');
  const browser = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'cgspec-chromium-')), {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1280, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
  });
  try {
    const page = browser.pages()[0] ?? await browser.newPage();
    await page.goto(pathToFileURL(REPORT).href, { waitUntil: 'load' });
    const bad = both[0];
    const section = page.locator(`details.op[data-op="${bad.op}"]`);
    await section.locator('summary').first().click();
    const kase = section.locator(`details.case[data-id="${bad.id}"][data-impl="${bad.impl}"]`);
    await kase.locator('summary').click();
    const svg = kase.locator('svg.clip-drawing');
    assert.ok(await svg.isVisible());
    for (const part of ['rect.window', 'line.input', 'line.expected', 'line.got']) {
      assert.equal(await svg.locator(part).count(), 1, part);
    }
    // the drawn answer ends where the program said, relative to the expected end: the two
    // lines differ exactly when the endpoints differ
    const lines = await svg.locator('line.expected, line.got').evaluateAll((ls) =>
      ls.map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a)))));
    const same = JSON.stringify([bad.expect.p0, bad.expect.p1]) === JSON.stringify([bad.got.p0, bad.got.p1]);
    assert.equal(JSON.stringify(lines[0]) === JSON.stringify(lines[1]), same);
    const box = await svg.boundingBox();
    assert.ok(box.width > 100 && box.height > 100);
    // the reference passes everything: none of its cases, so no drawing of it, is on the page
    assert.equal(await page.locator('details.case[data-impl="python"] svg.clip-drawing').count(), 0);
    if (SCREENSHOT) await kase.screenshot({ path: SCREENSHOT });
  } finally {
    await browser.close();
  }
});
