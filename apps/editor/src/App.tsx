import { useCallback, type CSSProperties, type DragEvent } from 'react';
import { ReactFlowProvider } from '@xyflow/react';
import { useEditor, useSlice } from './useEditor';
import { useShortcuts } from './useShortcuts';
import { useDocumentTitle } from './documentTitle';
import { importFile } from './actions';
import { Toolbar } from './panels/Toolbar';
import { Palette } from './panels/Palette';
import { GraphCanvas } from './canvas/GraphCanvas';
import { BottomPanel } from './panels/BottomPanel';
import { Resizer } from './panels/Resizer';
import { Viewport } from './viewport/Viewport';
import { RightTabs } from './panels/RightTabs';
import { Toasts } from './panels/Toasts';
import { Dialogs } from './panels/Dialogs';
import { Banners } from './panels/Banners';

/** The editor window: toolbar, palette | canvas over code/problems | viewport over inspector. */
export function App() {
  const editor = useEditor();
  const layout = useSlice(editor.ui, (s) => s.layout);
  const openFile = useCallback(
    () => document.querySelector<HTMLInputElement>('.sg-toolbar input[type=file]')?.click(),
    [],
  );
  useShortcuts(editor, openFile);

  const onDragOver = (e: DragEvent) => {
    if (e.dataTransfer.types.includes('Files')) {
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
    }
  };
  const onDrop = (e: DragEvent) => {
    const file = e.dataTransfer.files?.[0];
    if (!file) return;
    e.preventDefault();
    void importFile(editor, file);
  };

  const style = {
    '--palette-w': `${layout.paletteWidth}px`,
    '--right-w': `${layout.rightWidth}px`,
    '--viewport-h': `${layout.viewportHeight}px`,
    '--bottom-h': `${layout.bottomHeight}px`,
  } as CSSProperties;
  return (
    <ReactFlowProvider>
      <DocumentTitle />
      <div className="sg-app" style={style} onDragOver={onDragOver} onDrop={onDrop}>
        <Toolbar />
        <Banners />
        <div className="sg-main">
          <Palette />
          <Resizer size="paletteWidth" axis="x" sign={1} label="Resize palette" />
          <div className="sg-center">
            <GraphCanvas />
            <Resizer size="bottomHeight" axis="y" sign={-1} label="Resize code panel" />
            <BottomPanel />
          </div>
          <Resizer size="rightWidth" axis="x" sign={-1} label="Resize viewport column" />
          <div className="sg-right">
            <Viewport />
            <Resizer size="viewportHeight" axis="y" sign={1} label="Resize viewport" />
            <RightTabs />
          </div>
        </div>
        <Toasts />
        <Dialogs />
      </div>
    </ReactFlowProvider>
  );
}

/**
 * The tab title, in a component of its own: the save state changes two or three times an edit, and
 * App subscribing to it re-rendered the whole editor each time (80-200 ms in SwiftShader's page).
 */
function DocumentTitle() {
  useDocumentTitle();
  return null;
}
