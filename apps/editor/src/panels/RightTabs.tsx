import { useEditor, useSlice } from '../useEditor';
import { Inspector } from '../inspector/Inspector';
import { RenderOptionsPanel } from '../viewport/RenderOptionsPanel';
import { LightsPanel } from './LightsPanel';

/** Inspector, Render options and Lights, as tabs under the viewport. */
export function RightTabs() {
  const { ui } = useEditor();
  const tab = useSlice(ui, (s) => s.rightTab);
  return (
    <section className="sg-right-tabs" aria-label="Inspector, render options and lights">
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
        <button
          type="button"
          role="tab"
          aria-selected={tab === 'lights'}
          onClick={() => ui.getState().setRightTab('lights')}
        >
          Lights
        </button>
      </div>
      <div className="sg-tab-body sg-scroll">
        {tab === 'inspector' ? <Inspector /> : tab === 'render' ? <RenderOptionsPanel /> : <LightsPanel />}
      </div>
    </section>
  );
}
