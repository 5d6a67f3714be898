import { useEditor, useSlice } from '../useEditor';
import { Inspector } from '../inspector/Inspector';
import { RenderOptionsPanel } from '../viewport/RenderOptionsPanel';

/** Inspector and Render options, as tabs under the viewport. */
export function RightTabs() {
  const { ui } = useEditor();
  const tab = useSlice(ui, (s) => s.rightTab);
  return (
    <section className="sg-right-tabs" aria-label="Inspector and render options">
      <div className="sg-tabs" role="tablist">
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'inspector'}
          onClick={() => ui.getState().setRightTab('inspector')}
        >
          Inspector
        </button>
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'render'}
          onClick={() => ui.getState().setRightTab('render')}
        >
          Render
        </button>
      </div>
      <div className="sg-tab-body sg-scroll">{tab === 'inspector' ? <Inspector /> : <RenderOptionsPanel />}</div>
    </section>
  );
}
