// The one script of every reading page: the site's UI, then every figure on the page mounts its demo.
import { mountFigures, recordPageErrors } from './gl';
import { demoLoaders } from './chapters/registry';
import { initSiteUi } from './site/ui';

recordPageErrors();
initSiteUi();
mountFigures(document, demoLoaders);
