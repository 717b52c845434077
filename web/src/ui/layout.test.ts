import { describe, expect, it } from 'vitest';
import { LAYOUT_KEY, Layout, memoryStorage, readLayout } from './layout';

describe('Layout', () => {
  it('starts from the defaults: open on a wide host, collapsed on a narrow one', () => {
    const wide = new Layout(memoryStorage(), false);
    expect(wide.isCollapsed('plots')).toBe(false);
    expect(wide.guiOpen).toBe(true);
    const narrow = new Layout(memoryStorage(), true);
    expect(narrow.isCollapsed('plots')).toBe(true);
    expect(narrow.guiOpen).toBe(false);
  });

  it('keeps what the user chose across a reload (a new Layout on the same store)', () => {
    const store = memoryStorage();
    const first = new Layout(store, false);
    first.setCollapsed('retina', true);
    first.setGuiOpen(false);
    first.dismissHint();
    const again = new Layout(store, false);
    expect(again.isCollapsed('retina')).toBe(true);
    expect(again.isCollapsed('plots')).toBe(false);
    expect(again.guiOpen).toBe(false);
    expect(again.state.hintDismissed).toBe(true);
  });

  it('reads unreadable or foreign stored values as the defaults', () => {
    for (const raw of ['{not json', '42', 'null', JSON.stringify({ collapsed: { plots: 'yes' }, guiOpen: 3 })]) {
      const store = memoryStorage();
      store.setItem(LAYOUT_KEY, raw);
      const state = readLayout(store);
      expect(state.collapsed).toEqual({});
      expect(state.guiOpen).toBeUndefined();
      expect(state.hintDismissed).toBe(false);
    }
  });

  it('goes on when the store refuses to save', () => {
    const layout = new Layout({ getItem: () => null, setItem: () => { throw new Error('quota'); } }, false);
    expect(() => layout.setCollapsed('plots', true)).not.toThrow();
    expect(layout.isCollapsed('plots')).toBe(true);
  });
});
