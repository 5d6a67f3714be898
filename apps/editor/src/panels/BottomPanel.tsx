import { useEditor, useSlice } from '../useEditor';
import { CodePanel } from './CodePanel';
import { ProblemsPanel } from './ProblemsPanel';
import { Timeline } from '../timeline/Timeline';
import { useProblems } from '../shared/useProblems';

/** Code, Problems and the Timeline, as tabs under the canvas. */
export function BottomPanel() {
  const { ui } = useEditor();
  const tab = useSlice(ui, (s) => s.bottomTab);
  const count = useProblems().length;
  return (
    <section className="sg-bottom" aria-label="Code and problems">
      <div className="sg-tabs" role="tablist">
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'code'}
          onClick={() => ui.getState().setBottomTab('code')}
        >
          Code
        </button>
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'problems'}
          onClick={() => ui.getState().setBottomTab('problems')}
        >
          Problems {count > 0 && <span className="sg-badge">{count}</span>}
        </button>
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'timeline'}
          onClick={() => ui.getState().setBottomTab('timeline')}
        >
          Timeline
        </button>
      </div>
      <div className="sg-tab-body" hidden={tab !== 'code'}>
        <CodePanel />
      </div>
      <div className="sg-tab-body" hidden={tab !== 'problems'}>
        <ProblemsPanel />
      </div>
      {tab === 'timeline' && (
        <div className="sg-tab-body">
          <Timeline />
        </div>
      )}
    </section>
  );
}
