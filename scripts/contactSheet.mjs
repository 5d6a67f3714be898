// Tiles PNGs into one image for looking at many renders at once: node scripts/contactSheet.mjs OUT.png A.png B.png ...
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
const require = createRequire(new URL('../packages/cli/package.json', import.meta.url));
const { PNG } = require('pngjs');
const [out, ...files] = process.argv.slice(2);
const imgs = files.map((f) => PNG.sync.read(readFileSync(f)));
const cols = Math.ceil(Math.sqrt(imgs.length));
const w = Math.max(...imgs.map((i) => i.width));
const h = Math.max(...imgs.map((i) => i.height));
const rows = Math.ceil(imgs.length / cols);
const sheet = new PNG({ width: cols * w, height: rows * h });
imgs.forEach((img, k) => {
  const ox = (k % cols) * w;
  const oy = Math.floor(k / cols) * h;
  for (let y = 0; y < img.height; y++)
    img.data.copy(sheet.data, ((oy + y) * sheet.width + ox) * 4, y * img.width * 4, (y + 1) * img.width * 4);
});
writeFileSync(out, PNG.sync.write(sheet));
