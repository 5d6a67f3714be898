/**
 * How a long command (render, bench) ends early: on a signal or past its time limit. Both stop the
 * process at once with process.exit, because Playwright's exit hook then kills the Chromium it
 * launched and removes its profile, whereas a graceful close waits for the page, which may be in
 * the middle of a draw that takes minutes.
 */

/** Linux signal numbers, for the shell's exit-code convention 128 + n (Ctrl-C: 130). */
const SIGNALS = { SIGHUP: 1, SIGINT: 2, SIGTERM: 15 } as const;

/** The longest --timeout: setTimeout holds at most 2^31 - 1 ms (about 24.8 days). */
export const MAX_TIMEOUT_S = 86400;

function stop(message: string, code: number): never {
  process.stderr.write(`sdfgraph: ${message}\n`);
  process.exit(code);
}

/**
 * Runs a command's work so that SIGINT, SIGTERM and SIGHUP all stop it the same clean way (one line
 * naming the signal, exit 128 + its number, no stack trace), and, given `timeoutS`, so that past
 * that many seconds it stops with exit 1, saying how long it ran and how to raise the limit.
 */
export async function guarded<T>(name: string, work: () => Promise<T>, timeoutS?: number): Promise<T> {
  const t0 = performance.now();
  const handlers = Object.entries(SIGNALS).map(([signal, n]) => {
    const handler = () => stop(`${name} stopped by ${signal}`, 128 + n);
    process.on(signal, handler);
    return { signal, handler };
  });
  const timer =
    timeoutS === undefined
      ? undefined
      : setTimeout(() => {
          const ran = ((performance.now() - t0) / 1000).toFixed(1);
          stop(
            `${name} stopped after ${ran} s, its time limit (--timeout ${timeoutS}); raise the limit with --timeout SECONDS (at most ${MAX_TIMEOUT_S})`,
            1,
          );
        }, timeoutS * 1000);
  try {
    return await work();
  } finally {
    clearTimeout(timer);
    for (const { signal, handler } of handlers) process.off(signal, handler);
  }
}
