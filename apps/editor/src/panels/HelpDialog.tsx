import { useEditor } from '../useEditor';
import { Modal } from '../shared/Modal';

const SHORTCUTS: [string, string][] = [
  ['Ctrl/Cmd + Z', 'Undo'],
  ['Shift + Ctrl/Cmd + Z, Ctrl + Y', 'Redo'],
  ['Delete / Backspace', 'Delete the selection'],
  ['Ctrl/Cmd + C, X, V', 'Copy, cut, paste nodes (works between tabs)'],
  ['Ctrl/Cmd + D', 'Duplicate the selection'],
  ['Ctrl/Cmd + A', 'Select all nodes'],
  ['Ctrl/Cmd + G', 'Make a definition (your own node) of the selection'],
  ['Double-click an instance', 'Open its definition (Escape goes back up)'],
  ['F', 'Frame all nodes'],
  ['L', 'Auto-layout'],
  ['/', 'Search the palette'],
  ['Ctrl/Cmd + S', 'Save to a file'],
  ['Ctrl/Cmd + O', 'Open a file'],
  ['Escape', 'Clear the selection, close a dialog'],
  ['Tab', 'Move between panels and controls; Enter on a palette entry adds it'],
];

export function HelpDialog() {
  const { ui } = useEditor();
  return (
    <Modal title="Keyboard shortcuts" onClose={() => ui.getState().openDialog(null)}>
      <table className="sg-keys">
        <tbody>
          {SHORTCUTS.map(([k, v]) => (
            <tr key={k}>
              <th scope="row">
                <kbd>{k}</kbd>
              </th>
              <td>{v}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </Modal>
  );
}
