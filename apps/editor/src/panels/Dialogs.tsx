import { useEditor, useSlice } from '../useEditor';
import { ImportErrorsDialog } from './ImportErrorsDialog';
import { ShareDialog } from './ShareDialog';
import { GroupDialog } from './GroupDialog';
import { HelpDialog } from './HelpDialog';
import { PresetsDialog } from '../viewport/PresetsDialog';
import { DraftsDialog } from './DraftsDialog';
import { ExportDialog } from '../viewport/ExportDialog';
import { MeshDialog } from '../mesh/MeshDialog';
import { VideoExportDialog } from '../viewport/VideoExportDialog';

/** The one open dialog, if any. */
export function Dialogs() {
  const { ui } = useEditor();
  const dialog = useSlice(ui, (s) => s.dialog);
  switch (dialog) {
    case 'import-errors':
      return <ImportErrorsDialog />;
    case 'share':
      return <ShareDialog />;
    case 'group':
      return <GroupDialog />;
    case 'help':
      return <HelpDialog />;
    case 'presets':
      return <PresetsDialog />;
    case 'export':
      return <ExportDialog />;
    case 'video':
      return <VideoExportDialog />;
    case 'mesh':
      return <MeshDialog />;
    case 'drafts':
      return <DraftsDialog />;
    default:
      return null;
  }
}
