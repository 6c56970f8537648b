// Work that can wait for the browser to be idle, in one place for the runtime and the site.

/**
 * Runs `task` in idle time where the browser tells (requestIdleCallback), never later than
 * `timeout` ms; where it does not (Safari), after `otherwise` ms with a budget of 8 ms. The task
 * can ask how many milliseconds are left.
 */
export function whenIdle(task: (timeLeft: () => number) => void, timeout: number, otherwise = 0): void {
  if (typeof requestIdleCallback === 'function') {
    requestIdleCallback((deadline) => task(() => deadline.timeRemaining()), { timeout });
    return;
  }
  setTimeout(() => {
    const end = performance.now() + 8;
    task(() => end - performance.now());
  }, otherwise);
}
