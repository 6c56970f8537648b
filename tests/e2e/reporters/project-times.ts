// Prints, at the end of a Playwright run, how long each project took: from its first test's
// start to its last test's end (wall clock; projects run side by side on the workers), the sum
// of its tests' durations, and how many tests passed, failed and were skipped. CI's time budget
// is read from these lines.
import type { FullResult, Reporter, TestCase, TestResult } from '@playwright/test/reporter';

interface Times { first: number; last: number; busy: number; passed: number; failed: number; skipped: number }

export default class ProjectTimes implements Reporter {
  private readonly projects = new Map<string, Times>();
  private readonly started = Date.now();

  onTestEnd(test: TestCase, result: TestResult): void {
    const name = test.parent.project()?.name ?? '(none)';
    const t = this.projects.get(name) ?? { first: Infinity, last: 0, busy: 0, passed: 0, failed: 0, skipped: 0 };
    const start = result.startTime.getTime();
    t.first = Math.min(t.first, start);
    t.last = Math.max(t.last, start + result.duration);
    t.busy += result.duration;
    if (result.status === 'skipped') t.skipped++;
    else if (result.status === 'passed' || test.outcome() === 'flaky') t.passed++;
    else t.failed++;
    this.projects.set(name, t);
  }

  onEnd(result: FullResult): void {
    const min = (ms: number) => `${(ms / 60_000).toFixed(1)} min`;
    console.log(`\nTime per project (run: ${min(Date.now() - this.started)}, ${result.status}):`);
    for (const [name, t] of this.projects) {
      console.log(`  ${name.padEnd(18)} ${min(t.last - t.first).padStart(9)} wall, ${min(t.busy).padStart(9)} in tests, `
        + `${t.passed} passed, ${t.failed} failed, ${t.skipped} skipped`);
    }
  }

  printsToStdio(): boolean {
    return false;
  }
}
