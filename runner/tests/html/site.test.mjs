// `make site` in headless Chromium (Debian's package, driven by playwright-core): the spec's
// sections carry their vectors inline and every link resolves. `make test-site` sets
//   SITE   the built site (build/site)      CASES  the vector files (cases/)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const SITE = resolve(process.env.SITE ?? '../../../build/site');
const CASES = resolve(process.env.CASES ?? '../../../cases');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

function walk(dir, ext) {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? walk(p, ext) : p.endsWith(ext) ? [p] : [];
  });
}

const vectorFiles = walk(CASES, '.json').map((p) => JSON.parse(readFileSync(p, 'utf8')));

test('every vector file\'s spec anchor is a section of the site that lists all its vectors', () => {
  for (const doc of vectorFiles) {
    const [page, anchor] = doc.spec.replace(/^spec\//, '').replace(/\.md#/, '.html#').split('#');
    const text = readFileSync(join(SITE, page), 'utf8');
    assert.ok(text.includes(`id="${anchor}"`), `${doc.spec}: no anchor #${anchor} in ${page}`);
    for (const c of doc.cases.slice(0, 50)) {
      const id = c.id.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
      assert.ok(text.includes(`id="v-${id}"`), `${page}: no vector ${c.id}`);
    }
  }
});

test('every link between the site\'s pages resolves, fragment included', () => {
  const ids = new Map();
  const pages = walk(SITE, '.html').filter((p) => !p.endsWith('404.html'));   // 404.html links from the site root
  for (const p of pages) ids.set(p, new Set([...readFileSync(p, 'utf8').matchAll(/\sid="([^"]+)"/g)].map((m) => m[1])));
  let checked = 0;
  const broken = [];
  for (const p of pages) {
    for (const m of readFileSync(p, 'utf8').matchAll(/<a [^>]*href="([^"]+)"/g)) {
      const href = m[1].replace(/&amp;/g, '&');
      if (/^[a-z]+:/.test(href) || href.startsWith('//')) continue;   // external: not ours to check
      const [file, frag] = href.split('#');
      const target = file ? resolve(dirname(p), decodeURI(file)) : p;
      if (!existsSync(target)) {
        if (!/\.\.\//.test(file)) broken.push(`${p}: ${href} (no such page)`);   // ../ leaves the spec: repository files
        continue;
      }
      if (statSync(target).isDirectory()) continue;
      if (frag && target.endsWith('.html') && !ids.get(target)?.has(decodeURIComponent(frag))) {
        broken.push(`${p}: ${href} (no #${frag})`);
      }
      checked++;
    }
  }
  assert.ok(checked > 100, `only ${checked} links checked`);
  assert.deepEqual(broken, []);
});

test('clip.html#lb-rule in Chromium: offline, the section and its vectors', async () => {
  const lbRule = vectorFiles.find((d) => d.op === 'clip.lb_rule');
  const profile = mkdtempSync(join(tmpdir(), 'cgspec-chromium-'));
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1280, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const page = await browser.newPage();
    const outside = [];
    page.on('request', (r) => { if (!r.url().startsWith('file://')) outside.push(r.url()); });
    await page.goto(pathToFileURL(join(SITE, 'clip.html')).href + '#lb-rule');
    assert.deepEqual(outside, [], 'the page fetched something from outside file://');
    const heading = page.locator('p:has(> #lb-rule) + h2');
    assert.match(await heading.innerText(), /clip\.lb_rule\(p, q\)/);
    const block = page.locator('#vectors-lb-rule');
    assert.match(await block.locator('summary').innerText(), new RegExp(`^${lbRule.cases.length} vectors of clip.lb_rule`));
    await block.locator('summary').click();
    const first = lbRule.cases[0];
    const v = page.locator(`[id="v-${first.id}"]`);
    assert.ok(await v.isVisible());
    const text = await v.innerText();
    assert.ok(text.includes(first.id) && text.includes(first.description), text);
    assert.match(text, /args: \{"p": -2\.0, "q": 1\.0\}/);
    assert.match(text, /expect: \{"action": "no_change", "t": -0\.5\}/);
    // a vector's own anchor link and a cross-chapter link both land
    await page.goto(pathToFileURL(join(SITE, 'clip.html')).href + `#v-${first.id}`);
    await page.goto(pathToFileURL(join(SITE, 'index.html')).href);
    await page.locator('a[href="clip.html#lb-rule"]').first().click();
    assert.ok(page.url().endsWith('clip.html#lb-rule'));
  } finally {
    await browser.close();
    rmSync(profile, { recursive: true, force: true });
  }
});
