// Work that can wait for the browser to be idle, in one place for the runtime and the site.

let pending = 0;

/**
 * Runs `task` in idle time where the browser tells (requestIdleCallback), never later than
 * `timeout` ms; where it does not (Safari), after `otherwise` ms with a budget of 8 ms. The task
 * can ask how many milliseconds are left.
 */
export function whenIdle(task: (timeLeft: () => number) => void, timeout: number, otherwise = 0): void {
  pending++;
  const run = (timeLeft: () => number): void => {
    pending--;
    task(timeLeft);
  };
  if (typeof requestIdleCallback === 'function') {
    requestIdleCallback((deadline) => run(() => deadline.timeRemaining()), { timeout });
    return;
  }
  setTimeout(() => {
    const end = performance.now() + 8;
    run(() => end - performance.now());
  }, otherwise);
}

/** Idle tasks asked for and not run yet (the test hook's "is anything scheduled"). */
export function idleTasksPending(): number {
  return pending;
}
