// Placeholder until the site issue lands.
export function initSiteUi(): void {}
