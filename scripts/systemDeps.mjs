// Finds Chromium and glslangValidator; installs them with apt-get when running as root, otherwise
// stops at once with the one command that installs them.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';

const INSTALL = 'sudo apt-get update && sudo apt-get install -y chromium glslang-tools';

export function chromiumPath() {
  const candidates = [process.env.CHROMIUM_PATH, '/usr/bin/chromium', '/usr/bin/chromium-browser'].filter(Boolean);
  return candidates.find((p) => existsSync(p)) ?? null;
}

function hasGlslang() {
  return spawnSync('glslangValidator', ['--version'], { stdio: 'ignore' }).status === 0;
}

/** Ensures both tools exist; returns the Chromium path. Exits the process when they cannot be had. */
export function ensureSystemDeps() {
  if (chromiumPath() && hasGlslang()) return chromiumPath();
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot && spawnSync('apt-get', ['--version'], { stdio: 'ignore' }).status === 0) {
    console.log('Installing Chromium and glslang-tools with apt-get ...');
    execFileSync('apt-get', ['update'], { stdio: 'inherit' });
    execFileSync('apt-get', ['install', '-y', 'chromium', 'glslang-tools'], {
      stdio: 'inherit',
      env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
    });
    if (chromiumPath() && hasGlslang()) return chromiumPath();
  }
  const missing = [!chromiumPath() && 'Chromium (or set CHROMIUM_PATH)', !hasGlslang() && 'glslangValidator']
    .filter(Boolean)
    .join(' and ');
  console.error(`sdfgraph needs ${missing}. Install with:\n\n  ${INSTALL}\n`);
  process.exit(1);
}
