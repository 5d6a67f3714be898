/**
 * Which tabs of this origin are alive, told by the browser itself: each page holds a Web Lock named
 * after its tab id for as long as it lives, and the browser lets go of it when the page goes away,
 * a crashed or killed one included (Web Locks API, https://w3c.github.io/web-locks/: a lock is
 * released when the agent holding it terminates). A heartbeat could not tell this apart: background tabs' timers are
 * throttled to one a minute, while a crashed tab is reopened within a second.
 */
export interface TabLiveness {
  /** Marks this page's tab as alive until the page goes away. */
  hold(tab: string): void;
  /** The tabs alive now; null where the browser cannot say (no Web Locks outside a secure context). */
  aliveTabs(): Promise<ReadonlySet<string> | null>;
}

const LOCK_PREFIX = 'sdfgraph:tab:';

/** Tab liveness from `navigator.locks` (or the given lock manager); every answer is null without one. */
export function webLockLiveness(locks: LockManager | null | undefined = globalThis.navigator?.locks): TabLiveness {
  return {
    hold(tab) {
      // The callback's promise never settles, so the lock is held until the page dies.
      locks?.request(LOCK_PREFIX + tab, () => new Promise<never>(() => {})).catch(() => {});
    },
    async aliveTabs() {
      if (!locks) return null;
      try {
        const { held = [] } = await locks.query();
        return new Set(
          held.flatMap((l) => (l.name?.startsWith(LOCK_PREFIX) ? [l.name.slice(LOCK_PREFIX.length)] : [])),
        );
      } catch {
        return null;
      }
    },
  };
}
