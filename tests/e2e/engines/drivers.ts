// Drivers for the engines Playwright cannot bring here: Debian's Firefox over WebDriver BiDi
// (puppeteer-core) and WebKitGTK's MiniBrowser over W3C WebDriver (selenium-webdriver and
// WebKitWebDriver). Both need a display for WebGL2 (Mesa llvmpipe): see xvfb.ts. The suite
// talks to both through one small interface, so every check is written once.
import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import puppeteer, { type Browser as PuppeteerBrowser, type Page as PuppeteerPage } from 'puppeteer-core';
import { Builder, By, Key, type WebDriver } from 'selenium-webdriver';
import { freePort } from '../../../scripts/serve-site.mts';
import { restingInView } from './in-page';

export type EngineName = 'firefox' | 'webkit';
/** The keys a test presses on an element. */
export type PressKey = 'ArrowLeft' | 'ArrowRight' | 'Escape' | '/';

export interface Engine {
  readonly name: EngineName;
  /** Loads `url` and waits for the load event. */
  open(url: string): Promise<void>;
  /**
   * Runs `fn` in the page with JSON arguments and returns its (awaited) JSON result. `fn` must
   * not refer to anything outside itself: it is sent as source text.
   */
  run<T>(fn: (...args: never[]) => T | Promise<T>, ...args: unknown[]): Promise<T>;
  /** Waits until `predicate` (in-page.ts, e.g. isReady) holds in the page: asked every 20 ms, for at most 60 s. */
  waitFor(predicate: () => boolean): Promise<void>;
  /** Clicks the element `selector` as the reader would (a real click: the page gets user activation). */
  click(selector: string): Promise<void>;
  /** Presses a key on the element `selector` (focused first) as the reader would. */
  press(selector: string, key: PressKey): Promise<void>;
  /** Console errors and warnings the browser itself reported since the last `open` (Firefox only; WebKit has none to read). */
  consoleProblems(): string[];
  /** The viewport as a PNG (for looking at a page in this engine; no test compares these). */
  screenshot(): Promise<Buffer>;
  close(): Promise<void>;
}

export const FIREFOX_PATH = process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr';
export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER ?? '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = process.env.MINIBROWSER_PATH ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** Why an engine cannot run here, or null when it can. */
export function missing(name: EngineName): string | null {
  if (!process.env.DISPLAY) return 'no DISPLAY (Xvfb not installed?)';
  if (name === 'firefox') return existsSync(FIREFOX_PATH) ? null : `${FIREFOX_PATH} not installed`;
  if (!existsSync(WEBKIT_DRIVER)) return `${WEBKIT_DRIVER} not installed`;
  return existsSync(MINIBROWSER) ? null : `${MINIBROWSER} not installed`;
}

export const VIEWPORT = { width: 1200, height: 900 };

function source(fn: (...args: never[]) => unknown, args: unknown[]): string {
  return `(${fn.toString()})(...${JSON.stringify(args)})`;
}

/** The source of a wait in the page until `predicate` holds (the polling is the page's own, no driver round trip per look). */
function waitSource(predicate: () => boolean): string {
  return `(async (holds) => {
    const t0 = performance.now();
    while (!holds()) {
      if (performance.now() - t0 > 60_000) throw new Error(${JSON.stringify(`${predicate.name} never held in 60 s`)});
      await new Promise((r) => setTimeout(r, 20));
    }
  })(${predicate.toString()})`;
}

// Firefox reports a MathML element as invalid when it lays the page out while its parser has read
// only part of that element (a <mover> with its first child so far): now and then, on a long
// page. The parsed page's MathML is checked on its own (in-page.ts, mathmlProblems).
const PARTIAL_MATHML = /^Invalid markup: Incorrect number of children for <\w+\/> tag\.$/;

class Firefox implements Engine {
  readonly name = 'firefox';
  private problems: string[] = [];
  constructor(private readonly browser: PuppeteerBrowser, private readonly page: PuppeteerPage) {
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warn') this.problems.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => {
      const message = e instanceof Error ? e.message : String(e);
      if (!PARTIAL_MATHML.test(message)) this.problems.push(`uncaught: ${message}`);
    });
  }

  async open(url: string): Promise<void> {
    this.problems = [];
    await this.page.goto(url, { waitUntil: 'load' });
  }

  async run<T>(fn: (...args: never[]) => T | Promise<T>, ...args: unknown[]): Promise<T> {
    return (await this.page.evaluate(source(fn, args))) as T;
  }

  async waitFor(predicate: () => boolean): Promise<void> {
    await this.page.evaluate(waitSource(predicate));
  }

  async click(selector: string): Promise<void> {
    await this.run(restingInView, { selector });
    await this.page.click(selector);
  }

  async press(selector: string, key: PressKey): Promise<void> {
    await this.page.focus(selector);
    await this.page.keyboard.press(key);
  }

  consoleProblems(): string[] {
    return [...this.problems];
  }

  async screenshot(): Promise<Buffer> {
    return Buffer.from(await this.page.screenshot());
  }

  async close(): Promise<void> {
    await this.browser.close();
  }
}

export async function launchFirefox(): Promise<Engine> {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX_PATH,
    headless: false,            // headless Firefox gets no WebGL here; under Xvfb it does
    defaultViewport: VIEWPORT,
    extraPrefsFirefox: {
      'browser.shell.checkDefaultBrowser': false,
      'ui.prefersReducedMotion': 0,
      'layout.css.devPixelsPerPx': '1.0',
    },
  });
  const page = await browser.newPage();
  return new Firefox(browser, page);
}

class WebKit implements Engine {
  readonly name = 'webkit';
  constructor(private readonly driver: WebDriver, private readonly server: ChildProcess) {}

  async open(url: string): Promise<void> {
    await this.driver.get(url);
    // WebKitWebDriver's navigation at times answers once the document is parsed (readyState
    // 'interactive', module scripts not run yet), seen on a busy machine: wait for the load event.
    await this.evaluate(`document.readyState === 'complete' || new Promise((loaded) => addEventListener('load', () => loaded(true), { once: true }))`);
  }

  run<T>(fn: (...args: never[]) => T | Promise<T>, ...args: unknown[]): Promise<T> {
    return this.evaluate<T>(source(fn, args));
  }

  async waitFor(predicate: () => boolean): Promise<void> {
    await this.evaluate(waitSource(predicate));
  }

  private async evaluate<T>(expression: string): Promise<T> {
    const answer = (await this.driver.executeAsyncScript(
      `const done = arguments[arguments.length - 1];
       Promise.resolve().then(() => ${expression})
         .then((value) => done({ value }), (error) => done({ error: String(error) + '\\n' + (error && error.stack || '') }));`,
    )) as { value?: T; error?: string };
    if (answer.error !== undefined) throw new Error(`in WebKit: ${answer.error}`);
    return answer.value as T;
  }

  async click(selector: string): Promise<void> {
    await this.run(restingInView, { selector });
    await this.driver.findElement(By.css(selector)).click();
  }

  async press(selector: string, key: PressKey): Promise<void> {
    const element = await this.driver.findElement(By.css(selector));
    await this.driver.executeScript('arguments[0].focus()', element);
    await element.sendKeys({ ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT, Escape: Key.ESCAPE, '/': '/' }[key]);
  }

  consoleProblems(): string[] {
    return [];
  }

  async screenshot(): Promise<Buffer> {
    return Buffer.from(await this.driver.takeScreenshot(), 'base64');
  }

  async close(): Promise<void> {
    try {
      await this.driver.quit();
    } finally {
      this.server.kill();
    }
  }
}

export async function launchWebKit(): Promise<Engine> {
  const port = await freePort();
  const server = spawn(WEBKIT_DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`${url}/status`)).ok) break;
    } catch {
      await new Promise((r) => setTimeout(r, 100));
    }
  }
  const capabilities = {
    browserName: 'MiniBrowser',
    'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },  // --headless hangs
  };
  const driver = await new Builder().usingServer(url).withCapabilities(capabilities).build();
  await driver.manage().setTimeouts({ script: 60_000, pageLoad: 60_000 });
  // The window includes MiniBrowser's toolbar: size it so the page gets the suite's viewport.
  await driver.manage().window().setRect({ width: VIEWPORT.width, height: VIEWPORT.height });
  const inner = (await driver.executeScript('return [innerWidth, innerHeight]')) as [number, number];
  await driver.manage().window().setRect({
    width: VIEWPORT.width + (VIEWPORT.width - inner[0]),
    height: VIEWPORT.height + (VIEWPORT.height - inner[1]),
  });
  return new WebKit(driver, server);
}

export function launch(name: EngineName): Promise<Engine> {
  return name === 'firefox' ? launchFirefox() : launchWebKit();
}
