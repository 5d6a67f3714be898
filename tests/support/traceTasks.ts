/**
 * Reads a Chromium trace (Browser.startTracing with the `toplevel` and `devtools.timeline`
 * categories) for the tasks of one page's main thread: each task's wall time and its thread CPU
 * time (`tdur`), and what ran inside the longest ones. CPU time is the measure that holds on a loaded
 * machine; a task that waits on the GPU process (a synchronous GL query) shows a wall time well
 * above its CPU time.
 */

interface TraceEvent {
  name: string;
  cat: string;
  ph: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string; data?: Record<string, unknown> };
}

/** One main-thread task: milliseconds of CPU and wall time, and a short account of what ran. */
export interface Task {
  cpuMs: number;
  wallMs: number;
  what: string;
}

export interface TaskReport {
  /** How many tasks ran between the marks. */
  tasks: number;
  /** The longest tasks by CPU time (up to five), longest first. */
  longest: Task[];
  /** The longest tasks by wall time (up to three): a long one with little CPU waited (on the GPU process, or for a core). */
  longestWall: Task[];
  /** Every task over 10 ms of CPU, in order. */
  heavy: Task[];
}

const TASK_NAMES = new Set(['ThreadControllerImpl::RunTask', 'RunTask']);

/** The tasks of the thread that recorded `startMark` (a performance.mark), from that mark to `endMark`. */
export function mainThreadTasks(
  trace: { traceEvents: TraceEvent[] } | TraceEvent[],
  startMark: string,
  endMark: string,
): TaskReport {
  const events = Array.isArray(trace) ? trace : trace.traceEvents;
  const start = events.find((e) => e.name === startMark && e.cat.includes('user_timing'));
  const end = events.find((e) => e.name === endMark && e.cat.includes('user_timing'));
  if (!start || !end) throw new Error(`trace has no marks ${startMark} / ${endMark}`);
  const mainTid = rendererMainTid(events, start.pid) ?? start.tid;
  const onThread = events
    .filter((e) => e.pid === start.pid && e.tid === mainTid && e.ph === 'X' && e.dur !== undefined)
    .sort((a, b) => a.ts - b.ts);
  const tasks: TraceEvent[] = [];
  for (const e of onThread) {
    if (!TASK_NAMES.has(e.name) || e.ts < start.ts || e.ts > end.ts) continue;
    const last = tasks.at(-1);
    // A nested run loop's tasks sit inside an outer one: count the outer only.
    if (last && e.ts < last.ts + last.dur!) continue;
    tasks.push(e);
  }
  const describe = (t: TraceEvent): Task => ({
    cpuMs: Math.round((t.tdur ?? 0) / 1000),
    wallMs: Math.round(t.dur! / 1000),
    what: inside(onThread, t),
  });
  return {
    tasks: tasks.length,
    longest: [...tasks]
      .sort((a, b) => (b.tdur ?? 0) - (a.tdur ?? 0))
      .slice(0, 5)
      .map(describe),
    longestWall: [...tasks]
      .sort((a, b) => b.dur! - a.dur!)
      .slice(0, 3)
      .map(describe),
    heavy: tasks.filter((t) => (t.tdur ?? 0) > 10_000).map(describe),
  };
}

function rendererMainTid(events: TraceEvent[], pid: number): number | undefined {
  return events.find(
    (e) => e.pid === pid && e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain',
  )?.tid;
}

/** The three longest named pieces of work inside a task, with their wall milliseconds. */
function inside(onThread: TraceEvent[], task: TraceEvent): string {
  const parts = new Map<string, number>();
  for (const e of onThread) {
    if (e === task || TASK_NAMES.has(e.name) || e.ts < task.ts || e.ts + e.dur! > task.ts + task.dur!) continue;
    const label = labelOf(e);
    if (label) parts.set(label, Math.max(parts.get(label) ?? 0, e.dur!));
  }
  return (
    [...parts]
      .sort((a, b) => b[1] - a[1])
      .slice(0, 4)
      .map(([label, us]) => `${label} ${Math.round(us / 1000)}`)
      .join(', ') || '?'
  );
}

function labelOf(e: TraceEvent): string | null {
  const d = e.args?.data ?? {};
  if (e.name === 'FunctionCall')
    return `fn ${String(d.functionName || '(anon)')}@${String(d.url ?? '')
      .split('/')
      .pop()}:${String(d.lineNumber ?? '')}`;
  if (e.name === 'EventDispatch') return `event ${String(d.type)}`;
  if (
    e.name === 'TimerFire' ||
    e.name === 'FireAnimationFrame' ||
    e.name === 'Layout' ||
    e.name === 'UpdateLayoutTree' ||
    e.name === 'Paint'
  )
    return e.name;
  if (e.name === 'v8.compile' || e.name === 'EvaluateScript' || e.name === 'v8.evaluateModule') return e.name;
  return null;
}
