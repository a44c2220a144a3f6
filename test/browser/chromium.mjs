// Debian's chromium, headless, in a fresh profile, for the browser checks (copied beside them by
// setup_playwright.sh). close() ends it and removes the profile.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export async function launchChromium(executablePath, viewport) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'hemuro-chromium-'));
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath, headless: true, viewport,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const close = async () => {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { browser, close };
}
