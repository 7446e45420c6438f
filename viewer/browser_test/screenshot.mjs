// A screenshot of `scx view RUN...` at the end of the runs (for the README):
// node screenshot.mjs SCX_BINARY OUT.png RUN_DIR [RUN_DIR ...]
import { launchChromium, openViewer, startView } from './browser.mjs';

const [scx, png, ...runs] = process.argv.slice(2);
if (!scx || !png || runs.length === 0) throw new Error('usage: node screenshot.mjs SCX_BINARY OUT.png RUN_DIR...');
const view = await startView(scx, runs);
const chromium = await launchChromium();
try {
  const { page, errors } = await openViewer(chromium.context, view.url);
  await page.screenshot({ path: png });
  console.log(JSON.stringify(await page.evaluate(() => window.scxViewer.stats())));
  if (errors.length) throw new Error(`console errors: ${errors.join('; ')}`);
} finally {
  view.stop();
  await chromium.close();
}
