// viewer_test.js: the viewer in a real browser. Starts `icrender view --port 0` on the
// benchmark Cornell box, opens the page in headless Chromium (puppeteer-core over Debian's
// chromium), waits for the first image, drags across it to orbit, and checks that the shown
// image changed and that records_reused grew; saves a screenshot.
//   node viewer_test.js ICRENDER_BIN SCENE SCREENSHOT.png
// Exit 0: passed; 1: failed (the reason on stderr); 77: skipped (what is missing on stderr).
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');

const SKIP = 77;
const [bin, scene, screenshot] = process.argv.slice(2);
const chromium = process.env.CHROMIUM || ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => fs.existsSync(p));
if (!chromium) {
  console.error('SKIPPED: no chromium (apt-get install chromium, or ./setup.sh --extras)');
  process.exit(SKIP);
}
let puppeteer;
try {
  puppeteer = require('puppeteer-core');
} catch (e) {
  console.error('SKIPPED: no puppeteer-core (run `npm ci` in tests/browser, or ./setup.sh --extras)');
  process.exit(SKIP);
}

function fail(message) {
  console.error('FAILED: ' + message);
  process.exitCode = 1;
}

// Starts the server and resolves with its URL from the "icrender: viewing ... at URL" line.
function startServer() {
  const server = spawn(bin, ['view', scene, '--port', '0', '--width', '300', '--height', '200', '--spp', '8'],
                       { stdio: ['ignore', 'pipe', 'inherit'] });
  const url = new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/^icrender: viewing .+ at (http:\/\/127\.0\.0\.1:\d+\/)\n/);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error('icrender view exited with ' + code)));
    setTimeout(() => reject(new Error('no URL line within 20 s')), 20000).unref();
  });
  return { server, url };
}

// A digest of the pixels the page shows (the <img>, drawn into a canvas).
const shownPixels = (page) => page.evaluate(() => {
  const img = document.getElementById('view');
  const c = document.createElement('canvas');
  c.width = img.naturalWidth; c.height = img.naturalHeight;
  const ctx = c.getContext('2d');
  ctx.drawImage(img, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
  return c.width + 'x' + c.height + ':' + h;
});

(async () => {
  const { server, url } = startServer();
  let browser;
  try {
    const address = await url;
    browser = await puppeteer.launch({ executablePath: chromium, headless: true,
                                       args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
    const page = await browser.newPage();
    await page.setViewport({ width: 1000, height: 700 });
    const opened = Date.now();
    await page.goto(address);
    await page.waitForFunction(() => window.viewer && window.viewer.shownImageId > 0, { timeout: 15000 });
    console.log(`first image shown ${Date.now() - opened} ms after opening the page`);
    // The first view's last pass, so that its records are all in the cache.
    await page.waitForFunction(() => window.viewer.state && window.viewer.state.pass === window.viewer.state.passes &&
                                     window.viewer.shownImageId === window.viewer.state.image, { timeout: 20000 });
    const before = await page.evaluate(() => ({ state: window.viewer.state, id: window.viewer.shownImageId }));
    const pixelsBefore = await shownPixels(page);
    if (before.state.records_reused !== 0) fail('the first view reused records: ' + before.state.records_reused);

    const box = await (await page.$('#view')).boundingBox();
    const x = box.x + box.width / 2, y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; ++i) await page.mouse.move(x + 8 * i, y + 2 * i);
    await page.mouse.up();
    const moved = Date.now();
    await page.waitForFunction((id, eye) => {
      const v = window.viewer;
      return v.shownImageId > id && v.state.records_reused > 0 && JSON.stringify(v.state.image_camera.eye) !== eye &&
             v.shownImageId === v.state.image;
    }, { timeout: 15000 }, before.id, JSON.stringify(before.state.camera.eye));
    console.log(`first image of the moved view shown ${Date.now() - moved} ms after the drag`);
    const after = await page.evaluate(() => window.viewer.state);
    const pixelsAfter = await shownPixels(page);
    if (pixelsAfter === pixelsBefore) fail('the shown image did not change after the drag');
    if (!(after.records_reused >= before.state.records)) fail(`records_reused ${after.records_reused} < the first view's ${before.state.records} records`);
    console.log(`records_reused ${before.state.records_reused} -> ${after.records_reused}; eye ${JSON.stringify(before.state.camera.eye)} -> ${JSON.stringify(after.camera.eye)}`);
    if (screenshot) {
      await page.screenshot({ path: screenshot });
      console.log('screenshot: ' + screenshot);
    }
  } catch (e) {
    fail(e.message);
  } finally {
    if (browser) await browser.close();
    server.kill('SIGTERM');
  }
})();
