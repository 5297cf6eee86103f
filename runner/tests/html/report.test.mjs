// The HTML report of `cgspec report`, in headless Chromium (Debian's package, driven by
// playwright-core; no browser download). `make test-report` makes the inputs:
//   RESULTS     the `cgspec run --format json` file the page was made from
//   REPORT      the page (`cgspec report RESULTS -o REPORT`)
//   SCREENSHOT  where to save a full-page screenshot
// It checks the page loads offline (no request leaves file://), the matrix shows the counts the
// JSON has, and a failing case expands to its args, expected vs got, diff and spec section.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const RESULTS = resolve(process.env.RESULTS ?? 'results.json');
const REPORT = resolve(process.env.REPORT ?? 'report.html');
const SCREENSHOT = process.env.SCREENSHOT ? resolve(process.env.SCREENSHOT) : null;
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

const doc = JSON.parse(readFileSync(RESULTS, 'utf8'));
const counts = {};                       // "op|impl" -> {outcome: n}
for (const r of doc.records) {
  const key = `${r.op}|${r.impl}`;
  counts[key] ??= {};
  counts[key][r.outcome] = (counts[key][r.outcome] ?? 0) + 1;
}
const ops = [...new Set(doc.records.map((r) => r.op))].sort();
const failing = doc.records.filter((r) => r.outcome === 'fail');

test('the report loads offline, shows the matrix counts, and a failing case expands', async () => {
  assert.ok(failing.length > 0, 'the results must have failing cases for this test');
  const profile = mkdtempSync(join(tmpdir(), 'cgspec-chromium-'));
  // a fresh profile: playwright passes it as --user-data-dir
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1280, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  try {
    const page = browser.pages()[0] ?? await browser.newPage();
    const requests = [];
    page.on('request', (req) => requests.push(req.url()));
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(pathToFileURL(REPORT).href, { waitUntil: 'load' });

    // loads, offline: the one request is the page itself
    assert.match(await page.title(), /cgspec/);
    assert.deepEqual(requests.filter((u) => !u.startsWith('file://')), []);
    assert.deepEqual(errors, []);

    // the matrix: one row per op, one column per implementation, the counts of the JSON
    const rows = await page.locator('table.matrix tbody tr').count();
    assert.equal(rows, ops.length);
    const cells = await page.locator('td.cell').evaluateAll((tds) => tds.map((td) => ({
      op: td.dataset.op, impl: td.dataset.impl, cls: td.className, text: td.textContent,
      pass: Number(td.dataset.pass), fail: Number(td.dataset.fail), unsupported: Number(td.dataset.unsupported),
    })));
    for (const c of cells) {
      const want = counts[`${c.op}|${c.impl}`] ?? {};
      assert.equal(c.pass, want.pass ?? 0, `${c.op} ${c.impl} pass`);
      assert.equal(c.fail, want.fail ?? 0, `${c.op} ${c.impl} fail`);
      if (want.fail) {
        assert.match(c.text, new RegExp(`${want.fail} fail`));
        assert.match(c.cls, /some-fail/);            // coloured as failing
      } else if ((want.pass ?? 0) === Object.values(want).reduce((a, b) => a + b, 0)) {
        assert.match(c.cls, /all-pass/);
      }
    }
    const colours = await page.locator('td.cell.some-fail').first()
      .evaluate((td) => getComputedStyle(td).backgroundColor);
    assert.notEqual(colours, 'rgba(0, 0, 0, 0)');

    // drill down: click the failing cell, its op opens; expand a failing case
    const bad = failing[0];
    const cell = page.locator(`td.cell[data-op="${bad.op}"][data-impl="${bad.impl}"]`);
    await cell.click();
    const section = page.locator(`details.op[data-op="${bad.op}"]`);
    assert.equal(await section.evaluate((d) => d.open), true);
    const kase = section.locator(`details.case[data-id="${bad.id}"][data-impl="${bad.impl}"]`);
    assert.equal(await kase.evaluate((d) => d.open), false);
    await kase.locator('summary').click();
    assert.equal(await kase.evaluate((d) => d.open), true);
    for (const part of ['pre.args', 'pre.expected', 'pre.got', 'table.diff', 'code.spec']) {
      assert.ok(await kase.locator(part).isVisible(), `${part} visible`);
    }
    assert.equal((await kase.locator('code.spec').textContent()).trim(), bad.spec);
    const diffRows = await kase.locator('table.diff tbody tr').count();
    assert.equal(diffRows, Math.min(bad.diffs.length, 50));
    const firstField = await kase.locator('table.diff tbody tr td').first().textContent();
    assert.equal(firstField, bad.diffs[0].path || '(value)');
    assert.deepEqual(JSON.parse(await kase.locator('pre.args').textContent()), bad.args);

    if (SCREENSHOT) {
      // the matrix and the expanded case, from the top of the page
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: SCREENSHOT, clip: { x: 0, y: 0, width: 1280, height: 1150 }, fullPage: true });
    }
    assert.deepEqual(requests.filter((u) => !u.startsWith('file://')), []);
  } finally {
    await browser.close();
    rmSync(profile, { recursive: true, force: true });
  }
});
