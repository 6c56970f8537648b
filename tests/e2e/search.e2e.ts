// The search over the whole book: opened by its button or the key /, it finds German word forms
// ("Matrizen" finds the Matrix sections), shows where each hit stands with the hit marked, goes
// there by keyboard, closes with Escape, treats what is typed as text, and is usable with axe.
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { expect, openPage, test } from './fixtures';

async function typeQuery(page: Page, query: string): Promise<void> {
  const input = page.getByRole('searchbox', { name: 'Suchbegriffe' });
  await expect(input).toBeFocused();
  await input.fill(query);
}

test.describe('search', () => {
  test('the key / opens it; "Matrizen" finds the matrix sections with the word marked; Enter goes to the first hit', async ({ page }) => {
    await openPage(page, 'kapitel/1.html');
    await page.keyboard.press('/');
    const dialog = page.getByRole('dialog', { name: 'Im Buch suchen' });
    await expect(dialog).toBeVisible();
    await typeQuery(page, 'Matrizen');
    await expect(dialog.getByRole('status')).toHaveText(/^\d+ Treffer für «Matrizen»/);
    const hits = dialog.locator('.search-results > li');
    // the first hits are chapter sections about matrices, each with chapter and section number
    await expect(hits.first().locator('.search-where')).toHaveText(/^Kapitel [34] · \d\.\d/);
    const titles = await dialog.locator('.search-results .search-title').allTextContents();
    expect(titles.slice(0, 5).some((t) => /Matri(x|zen)/.test(t)), titles.join(' | ')).toBe(true);
    // both word forms are marked in the snippets, and only as text
    const marked = new Set((await dialog.locator('.search-snippet mark').allTextContents()).map((m) => m.toLowerCase()));
    expect(marked.has('matrix') && marked.has('matrizen'), [...marked].join(', ')).toBe(true);

    const firstHref = await hits.first().locator('a').getAttribute('href');
    await page.keyboard.press('Enter');
    await expect(page).toHaveURL(firstHref!);
    const target = decodeURIComponent(new URL(firstHref!).hash.slice(1));
    await expect(page.locator(`[id="${target}"]`)).toBeInViewport();
  });

  test('the button opens it, arrow keys walk the hits, Escape closes it and gives the focus back', async ({ page }) => {
    await openPage(page, 'glossar.html');
    const button = page.getByRole('button', { name: 'Suchen' });
    await button.click();
    await typeQuery(page, 'Nebel');
    const dialog = page.getByRole('dialog', { name: 'Im Buch suchen' });
    await expect(dialog.getByRole('status')).toHaveText(/Treffer für «Nebel»/);
    await page.keyboard.press('ArrowDown');
    await expect(dialog.locator('.search-results a').first()).toBeFocused();
    await expect(dialog.locator('.search-results a').first()).toContainText('Kapitel 8 · 8.1');
    await page.keyboard.press('ArrowDown');
    await expect(dialog.locator('.search-results a').nth(1)).toBeFocused();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await expect(page.getByRole('searchbox', { name: 'Suchbegriffe' })).toBeFocused();

    const axe = await new AxeBuilder({ page }).include('.search-dialog').options({ resultTypes: ['violations'] }).analyze();
    expect(axe.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);

    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();
    await expect(button).toBeFocused();
  });

  test('what is typed stays text, a word not in the book says so, and / in a field types a slash', async ({ page }) => {
    await openPage(page, 'kapitel/3.html');
    await page.keyboard.press('/');
    await typeQuery(page, '<img src=x onerror="document.title=1"> Matrix');
    const dialog = page.getByRole('dialog', { name: 'Im Buch suchen' });
    await expect(dialog.getByRole('status')).toHaveText(/«<img src=x onerror="document.title=1"> Matrix»/);
    expect(await page.locator('.search-dialog img').count()).toBe(0);
    await typeQuery(page, 'Donaudampfschifffahrt');
    await expect(dialog.getByRole('status')).toHaveText('Keine Treffer für «Donaudampfschifffahrt».');
    await page.keyboard.press('Escape');

    // an exercise's answer field: the slash is part of the answer, not the shortcut
    const field = page.locator('aside.aufgabe input[type="text"], aside.aufgabe input:not([type])').first();
    await field.scrollIntoViewIfNeeded();
    await field.click();
    await page.keyboard.type('1/4');
    await expect(field).toHaveValue('1/4');
    await expect(dialog).toBeHidden();
  });

  test('a hit on another page opens there at the hit, under the site\'s sub-path', async ({ page, baseURL }) => {
    await openPage(page, 'index.html');
    await page.keyboard.press('/');
    await typeQuery(page, 'Gateau');
    const link = page.locator('.search-results a').filter({ hasText: 'Kapitel 6' }).first();
    await expect(link).toHaveAttribute('href', `${baseURL}kapitel/6.html#s-6-4`);
    await link.click();
    await expect(page).toHaveURL(/\/lehrbuch\/kapitel\/6\.html#s-6-4$/);
    await expect(page.locator('#s-6-4 > h2')).toBeInViewport();
  });
});
