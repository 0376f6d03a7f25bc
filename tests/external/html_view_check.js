#!/usr/bin/env node
// Opens every design_K.html of the given result folders in headless Chromium (through
// playwright-core) with #selftest, and checks what the page reports: no console or page
// errors, every frame drew the scene, the animation advanced, the page shows every URDF
// visual, and its forward kinematics puts the tool where result.json says.
//   NODE_PATH=<dir with playwright-core> node html_view_check.js CHROMIUM OUTDIR...
const fs = require('fs');
const path = require('path');
const { chromium } = require('playwright-core');

async function checkView(browser, dir, design) {
  const file = path.resolve(dir, design.view);
  const problems = [];
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  page.on('console', m => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', e => problems.push(`page error: ${e.message}`));
  await page.goto('file://' + file + '#selftest');
  await page.waitForFunction(() => document.getElementById('selftest').textContent !== 'pending', null, { timeout: 60000 });
  const r = JSON.parse(await page.textContent('#selftest'));
  await page.close();
  for (const e of r.errors || []) problems.push(`error in the page: ${e}`);
  if (!r.frames) return problems.concat('the page reported no frames');
  const canvas = r.width * r.height;
  r.frames.forEach((f, i) => {
    if (f.drawn < 0.01 * canvas) problems.push(`frame ${i} drew ${f.drawn} of ${canvas} pixels`);
  });
  const clocks = new Set(r.frames.map(f => f.clock));
  if (r.duration > 0 && clocks.size !== r.frames.length) problems.push(`the clock did not advance: ${[...clocks].join(', ')}`);
  if (r.duration > 0 && new Set(r.frames.map(f => f.hash)).size < 2) problems.push('every frame drew the same picture');
  const urdf = fs.readFileSync(path.resolve(dir, design.urdf), 'utf8');
  const visuals = (urdf.match(/<visual[\s>]/g) || []).length;
  if (r.visuals !== visuals) problems.push(`the page shows ${r.visuals} solids, the URDF has ${visuals} visuals`);
  for (const t of design.targets) {
    const i = r.target_ids.indexOf(t.target);
    if (i < 0) { problems.push(`target ${t.target} is not in the view`); continue; }
    const err = Math.hypot(...r.tool_at_targets[i].map((x, k) => x - t.tool_position[k]));
    if (!(err < 1e-5)) problems.push(`target ${t.target}: the view puts the tool ${err} m from result.json's tool_position`);
  }
  return problems;
}

(async () => {
  const [exe, ...dirs] = process.argv.slice(2);
  const browser = await chromium.launch({
    executablePath: exe,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run'] });
  let failed = 0, checked = 0;
  for (const dir of dirs) {
    const result = JSON.parse(fs.readFileSync(path.join(dir, 'result.json'), 'utf8'));
    for (const d of result.designs) {
      if (!d.view) { console.log(`FAIL ${dir} design ${d.id}: no view written`); failed++; continue; }
      const problems = await checkView(browser, dir, d);
      checked++;
      if (problems.length) { failed++; console.log(`FAIL ${dir}/${d.view}: ${problems.join('; ')}`); }
      else console.log(`ok   ${dir}/${d.view}`);
    }
  }
  await browser.close();
  console.log(`html_view_check: ${checked} views, ${failed} failed`);
  process.exit(failed || checked === 0 ? 1 : 0);
})().catch(e => { console.error(`html_view_check: ${e.message}`); process.exit(1); });
