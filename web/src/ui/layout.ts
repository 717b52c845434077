/**
 * The panels' layout state: each docked panel (`section.panel` with a `.panel-header`
 * button) collapses to its header and opens again; the control panel (lil-gui) opens and
 * closes; the throwing hint is dismissed once. The state survives a reload in localStorage
 * (the app page; an embedded element keeps it per page view only), and a narrow host starts
 * with the control panel and the panels collapsed, so the human has the screen.
 */

/** Where the layout is kept in localStorage (versioned: a new layout ignores an old key). */
export const LAYOUT_KEY = 'homunculus.layout.v1';
/** Below this host width (CSS px) the control panel and the docked panels start collapsed. */
export const NARROW_HOST_PX = 640;

export interface LayoutState {
  /** Collapsed docked panels, by their data-panel name. */
  collapsed: Record<string, boolean>;
  /** Whether the control panel is open. */
  guiOpen?: boolean;
  /** Whether the throwing hint was dismissed (or a ball thrown). */
  hintDismissed?: boolean;
}

/** A key-value store (localStorage, or a Map for an embedded element). */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** localStorage where the page may use it (a sandboxed frame throws on access), else null. */
export function pageStorage(): KeyValueStore | null {
  try {
    const storage = globalThis.localStorage;
    const probe = `${LAYOUT_KEY}.probe`;
    storage.setItem(probe, '1');
    storage.removeItem(probe);
    return storage;
  } catch {
    return null;
  }
}

/** A store that lives as long as the page view (for an embedded element, or without localStorage). */
export function memoryStorage(): KeyValueStore {
  const map = new Map<string, string>();
  return { getItem: (key) => map.get(key) ?? null, setItem: (key, value) => void map.set(key, value) };
}

/** The stored layout, or an empty one when nothing (or something unreadable) is stored. */
export function readLayout(store: KeyValueStore): LayoutState {
  try {
    const raw = store.getItem(LAYOUT_KEY);
    const parsed: unknown = raw === null ? null : JSON.parse(raw);
    if (typeof parsed !== 'object' || parsed === null) return { collapsed: {}, hintDismissed: false };
    const value = parsed as Record<string, unknown>;
    const collapsed: Record<string, boolean> = {};
    if (typeof value.collapsed === 'object' && value.collapsed !== null) {
      for (const [name, flag] of Object.entries(value.collapsed)) if (typeof flag === 'boolean') collapsed[name] = flag;
    }
    return {
      collapsed,
      guiOpen: typeof value.guiOpen === 'boolean' ? value.guiOpen : undefined,
      hintDismissed: value.hintDismissed === true,
    };
  } catch {
    return { collapsed: {}, hintDismissed: false }; // unreadable JSON: start from the defaults
  }
}

export class Layout {
  readonly state: LayoutState;

  constructor(
    private readonly store: KeyValueStore,
    /** Whether the host is narrow (a phone): collapsed by default. */
    readonly narrow: boolean,
  ) {
    this.state = readLayout(store);
  }

  /** Whether the panel `name` is collapsed (stored, else: collapsed on a narrow host). */
  isCollapsed(name: string): boolean {
    return this.state.collapsed[name] ?? this.narrow;
  }

  /** Whether the control panel starts open (stored, else: closed on a narrow host). */
  get guiOpen(): boolean {
    return this.state.guiOpen ?? !this.narrow;
  }

  setCollapsed(name: string, collapsed: boolean): void {
    this.state.collapsed[name] = collapsed;
    this.save();
  }

  setGuiOpen(open: boolean): void {
    this.state.guiOpen = open;
    this.save();
  }

  dismissHint(): void {
    if (this.state.hintDismissed === true) return;
    this.state.hintDismissed = true;
    this.save();
  }

  /**
   * Make every `section.panel` under `root` collapsible by its header, starting as stored;
   * `onChange` runs after each toggle (the framing follows the new layout).
   */
  bindPanels(root: ParentNode, onChange: () => void): void {
    for (const section of root.querySelectorAll<HTMLElement>('section.panel')) {
      const name = section.dataset.panel ?? '';
      const header = section.querySelector<HTMLButtonElement>('.panel-header');
      if (header === null) continue;
      const apply = (collapsed: boolean) => {
        section.classList.toggle('collapsed', collapsed);
        header.setAttribute('aria-expanded', String(!collapsed));
      };
      apply(this.isCollapsed(name));
      header.addEventListener('click', () => {
        const collapsed = !section.classList.contains('collapsed');
        apply(collapsed);
        this.setCollapsed(name, collapsed);
        onChange();
      });
    }
  }

  private save(): void {
    try {
      this.store.setItem(LAYOUT_KEY, JSON.stringify(this.state));
    } catch {
      // storage full or refused: the layout still works for this page view
    }
  }
}
