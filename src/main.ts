// The one script of every reading page: the site's UI, then every figure on the page mounts its
// demo and every exercise its form.
import { mountExercises, mountFigures, recordPageErrors } from './gl';
import { demoLoaders, exerciseLoaders } from './chapters/registry';
import { initSiteUi } from './site/ui';
import { initOffline } from './site/offline';

recordPageErrors();
initSiteUi();
initOffline();
mountFigures(document, demoLoaders);
// the exercises' forms after the first paint: the text comes first
requestAnimationFrame(() => setTimeout(() => void mountExercises(document, exerciseLoaders), 0));
