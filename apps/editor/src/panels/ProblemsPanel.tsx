import { useEditor, useSlice } from '../useEditor';
import { useProblems } from '../shared/useProblems';
import { selectProblemNode } from '../store/scope';

/** Every compile and shader problem; clicking one selects its node. */
export function ProblemsPanel() {
  const { docs, autosave } = useEditor();
  const problems = useProblems();
  const saveError = useSlice(autosave.state, (s) => s.error);
  if (problems.length === 0 && !saveError) return <p className="sg-muted sg-pad">No problems. The graph compiles.</p>;
  return (
    <ul className="sg-problems" aria-label="Problems">
      {saveError && (
        <li className="is-error">
          <span className="sg-problem-where">autosave</span>
          <span>{saveError}</span>
        </li>
      )}
      {problems.map((p, i) => (
        <li key={i} className={p.severity === 'error' ? 'is-error' : 'is-warning'}>
          <span className="sg-problem-sev">{p.severity}</span>
          {p.nodeId ? (
            <button
              type="button"
              className="sg-link sg-problem-where"
              onClick={() => selectProblemNode(docs, p.path, p.nodeId!)}
              title="Select this node"
            >
              {p.nodeId}
            </button>
          ) : (
            <span className="sg-problem-where">{p.path}</span>
          )}
          <span>{p.message}</span>
        </li>
      ))}
    </ul>
  );
}
