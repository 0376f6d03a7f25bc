#!/usr/bin/env node
// A PNG of a design_K.html (how docs/images/hebi-wearable-view.png was made), with the
// playwright-core and Chromium that `scripts/setup --tests` installs:
//   NODE_PATH=build/npm/node_modules node scripts/screenshot.js OUT/design_1.html view.png
const path = require('path');
const { chromium } = require('playwright-core');
(async () => {
  const [html, png] = process.argv.slice(2);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });
  const page = await browser.newPage({ viewport: { width: 900, height: 600 } });
  await page.goto('file://' + path.resolve(html));
  await page.waitForTimeout(1500);  // the animation runs in real time; a moment into it
  await page.screenshot({ path: png });
  await browser.close();
})().catch(e => { console.error(`screenshot: ${e.message}`); process.exit(1); });
