import { chromium } from '@playwright/test';
const base = ['--headless=new','--no-sandbox','--disable-background-networking','--disable-component-update','--disable-sync','--no-first-run','--enable-unsafe-webgpu','--use-angle=swiftshader','--enable-unsafe-swiftshader', ...process.argv.slice(2)];
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: base });
const page = await browser.newPage();
page.on('console', m => console.log('console', m.type(), m.text()));
await page.goto('http://127.0.0.1:4999/healthz'); if (process.env.NOFEAT) await page.evaluate(() => { window.NOFEAT = 1; });
const r = await page.evaluate(async () => {
  const adapter = await navigator.gpu.requestAdapter({ featureLevel: 'compatibility' });
  const features = [...adapter.features];
  const device = await adapter.requestDevice(window.NOFEAT ? {} : { requiredFeatures: features });
  let lost = null; device.lost.then(i => { lost = i.message; });
  const canvas = document.createElement('canvas'); document.body.append(canvas);
  const ctx = canvas.getContext('webgpu');
  ctx.configure({ device, format: navigator.gpu.getPreferredCanvasFormat() });
  for (let i = 0; i < 300; i++) {
    const enc = device.createCommandEncoder();
    const pass = enc.beginRenderPass({ colorAttachments: [{ view: ctx.getCurrentTexture().createView(), loadOp: 'clear', storeOp: 'store', clearValue: { r: 1, g: 0, b: 0, a: 1 } }] });
    pass.end(); device.queue.submit([enc.finish()]);
    await new Promise(r => requestAnimationFrame(r));
  }
  return { lost, info: adapter.info.description };
});
console.log(JSON.stringify(r));
await browser.close();
