import { createStore, type StoreApi } from 'zustand/vanilla';
import { getKind } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import type { AsyncStorage } from './autosave';
import { describeStorageError } from './autosave';
import { updateIn } from './drafts';
import { extractFragment, parseFragment, type Fragment } from './fragment';
import type { DefinitionBundle } from './definitionFiles';

/** A param of a group that its user chose to show when the group is inserted. */
export interface ExposedParam {
  node: string;
  param: string;
  /** What the group's inspector calls it, e.g. "blob size". */
  label: string;
}

/**
 * A user-defined node: part of a graph saved under a name. Inserting it adds real nodes, so documents
 * stay valid against the scene format; the exposed params are what its inspector offers.
 */
export interface Group {
  id: string;
  name: string;
  fragment: Fragment;
  exposed: ExposedParam[];
  createdAt: number;
}

/** One inserted copy of a group: which new nodes came from it and where its exposed params went. */
export interface GroupInstance {
  groupId: string;
  name: string;
  nodes: string[];
  exposed: ExposedParam[];
}

/** A definition kept in the personal library (with the definitions it uses), for use in other scenes. */
export interface SavedDefinition extends DefinitionBundle {
  /** The library entry's key (the definition's id and the time it was saved). */
  key: string;
  name: string;
  savedAt: number;
}

export interface LibraryState {
  /** Groups saved before definitions existed: inserting one still pastes its nodes. */
  groups: Group[];
  definitions: SavedDefinition[];
  instances: GroupInstance[];
  error: string | null;
}

export interface Library {
  state: StoreApi<LibraryState>;
  load(): Promise<void>;
  add(group: Group): Promise<void>;
  remove(id: string): Promise<void>;
  /** Records an inserted copy, mapping the group's node ids to the new ones. */
  recordInstance(group: Group, ids: ReadonlyMap<string, string>): void;
  /** Keeps a definition; one saved before under the same title is replaced. */
  addDefinition(bundle: DefinitionBundle): Promise<void>;
  removeDefinition(key: string): Promise<void>;
}

export const LIBRARY_KEY = 'sdfgraph:library';
/** Saved definitions live under their own key: tabs of older versions rewrite the group list and would drop them. */
export const DEFINITIONS_KEY = 'sdfgraph:definitions';

/**
 * Reads the stored definitions, checking only the shape of an entry: the definitions themselves are
 * checked when they are added to a scene, and an entry this version cannot use stays stored.
 */
function readDefinitions(raw: unknown): SavedDefinition[] {
  if (!Array.isArray(raw)) return [];
  return (raw as Partial<SavedDefinition>[]).filter(
    (d): d is SavedDefinition =>
      !!d &&
      typeof d.key === 'string' &&
      typeof d.name === 'string' &&
      typeof d.main === 'string' &&
      Array.isArray(d.definitions) &&
      d.definitions.length > 0,
  );
}

/** Builds a group from the selected nodes of `doc`. */
export function makeGroup(
  doc: SceneDocument,
  ids: readonly string[],
  name: string,
  exposed: ExposedParam[],
  now = Date.now(),
): Group {
  const fragment = extractFragment(doc, ids);
  const present = new Set(fragment.nodes.map((n) => n.id));
  return {
    id: `g${now.toString(36)}${Math.floor(Math.random() * 1e6).toString(36)}`,
    name: name.trim().slice(0, 80) || 'Group',
    fragment,
    exposed: exposed.filter((e) => present.has(e.node)),
    createdAt: now,
  };
}

/** Lists every param of the fragment's nodes, as candidates for exposure. */
export function exposableParams(fragment: Fragment): ExposedParam[] {
  const out: ExposedParam[] = [];
  for (const n of fragment.nodes) {
    const kind = getKind(n.kind);
    for (const p of kind?.params ?? []) out.push({ node: n.id, param: p.name, label: `${n.label || n.id} ${p.name}` });
  }
  return out;
}

function readGroups(raw: unknown): Group[] {
  if (!Array.isArray(raw)) return [];
  const out: Group[] = [];
  for (const g of raw as Partial<Group>[]) {
    if (!g || typeof g.id !== 'string' || typeof g.name !== 'string') continue;
    const fragment = parseFragment(JSON.stringify(g.fragment ?? null));
    if (!fragment) continue;
    const exposed = Array.isArray(g.exposed)
      ? g.exposed
          .filter((e) => e && typeof e.node === 'string' && typeof e.param === 'string')
          .map((e) => ({ node: e.node, param: e.param, label: String(e.label ?? e.param).slice(0, 80) }))
      : [];
    out.push({ id: g.id, name: g.name.slice(0, 80), fragment, exposed, createdAt: Number(g.createdAt) || 0 });
  }
  return out;
}

/**
 * The user's library of groups, kept in IndexedDB (through `storage`). Tabs share it, so a change is
 * never a write of this tab's list (which would drop the groups another tab added since this one
 * loaded): each add or remove is applied to the stored list in one read-modify-write step (one
 * IndexedDB transaction, which other tabs cannot interleave), and the tab then shows the merged list.
 */
export function createLibrary(storage: AsyncStorage, key = LIBRARY_KEY): Library {
  const state = createStore<LibraryState>()(() => ({ groups: [], definitions: [], instances: [], error: null }));
  /** Applies `op` to this tab's list at once, and to the stored list in one step. */
  const change = async (op: (groups: Group[]) => Group[]) => {
    // Shown at once; replaced by the merged list when the write is done.
    state.setState({ groups: op(state.getState().groups) });
    try {
      let merged: Group[] = [];
      await updateIn(storage, key, (old) => (merged = op(readGroups(old))));
      state.setState({ groups: merged, error: null });
    } catch (e) {
      state.setState({ error: describeStorageError(e).replace('Autosave failed', 'Saving the group library failed') });
    }
  };
  const changeDefinitions = async (op: (list: SavedDefinition[]) => SavedDefinition[]) => {
    state.setState({ definitions: op(state.getState().definitions) });
    try {
      let merged: SavedDefinition[] = [];
      // An entry this version cannot read is kept as it was stored.
      await updateIn(storage, DEFINITIONS_KEY, (old) => {
        const kept = Array.isArray(old) ? old.filter((d) => !readDefinitions([d]).length) : [];
        merged = op(readDefinitions(old));
        return [...kept, ...merged];
      });
      state.setState({ definitions: merged, error: null });
    } catch (e) {
      state.setState({ error: describeStorageError(e).replace('Autosave failed', 'Saving the library failed') });
    }
  };
  return {
    state,
    async load() {
      try {
        const [groups, definitions] = await Promise.all([storage.get(key), storage.get(DEFINITIONS_KEY)]);
        state.setState({ groups: readGroups(groups), definitions: readDefinitions(definitions) });
      } catch (e) {
        state.setState({ error: describeStorageError(e) });
      }
    },
    addDefinition(bundle) {
      const main = bundle.definitions.find((d) => d.id === bundle.main);
      const name = main?.name ?? bundle.main;
      const entry: SavedDefinition = {
        ...structuredClone(bundle),
        key: `${bundle.main}-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`,
        name,
        savedAt: Date.now(),
      };
      return changeDefinitions((list) => [...list.filter((d) => d.name !== name), entry]);
    },
    removeDefinition: (k) => changeDefinitions((list) => list.filter((d) => d.key !== k)),
    add: (group) => change((groups) => [...groups.filter((g) => g.id !== group.id), group]),
    remove: (id) => change((groups) => groups.filter((g) => g.id !== id)),
    recordInstance(group, ids) {
      const instance: GroupInstance = {
        groupId: group.id,
        name: group.name,
        nodes: [...ids.values()],
        exposed: group.exposed.filter((e) => ids.has(e.node)).map((e) => ({ ...e, node: ids.get(e.node)! })),
      };
      state.setState({ instances: [...state.getState().instances.slice(-49), instance] });
    },
  };
}
