// The side panel's sections fold so that the panel fits its window without a scrollbar (down to 800x600, where
// the panel is about 330 px tall and its sections, all open, need over 700). When the open sections are taller
// than the panel, the one used longest ago folds, until they fit or one is left; when the window grows again,
// sections folded for room open again. A section folded by hand stays folded until opened by hand. A lone section
// still taller than the panel (16 samples and many runs) scrolls inside itself, so the panel never does.

export class Sidebar {
  constructor(el) {
    this.el = el;
    this.sections = [...el.querySelectorAll('.panel[data-section]')];
    this.lastUse = new Map(this.sections.map((s, i) => [s, this.sections.length - i])); // higher = more recent
    this.clock = this.sections.length;
    this.foldedForRoom = new Set();
    for (const section of this.sections) this._bind(section);
    // Both observers report after the change and before it is painted, so a refit never shows a scrollbar. Folding
    // changes no size of the panel itself and no text in it: neither observer calls fit again.
    new ResizeObserver(() => this.fit()).observe(el);
    // New content (samples, runs, a preset's fields, an error line) changes the sections' heights.
    new MutationObserver(() => this.fit()).observe(el, { childList: true, subtree: true, characterData: true });
  }

  _bind(section) {
    section.querySelector('.fold').addEventListener('click', () => {
      if (this.isOpen(section)) {
        this.foldedForRoom.delete(section); // by hand: not opened again on its own
        this._setOpen(section, false);
        this.fit(); // the room it leaves goes to the sections folded for room
      } else {
        this.show(section.dataset.section);
      }
    });
    // Working in a section makes it the one to keep open.
    section.addEventListener('pointerdown', () => this.touch(section), true);
    section.addEventListener('focusin', () => this.touch(section));
  }

  section(name) {
    return this.sections.find((s) => s.dataset.section === name) || null;
  }

  isOpen(section) {
    return !section.classList.contains('folded');
  }

  touch(section) {
    this.lastUse.set(section, ++this.clock);
  }

  /** Open section ``name`` (the one in use: others fold if there is no room for it). */
  show(name) {
    const section = this.section(name);
    if (!section) return;
    this.touch(section);
    this.foldedForRoom.delete(section);
    this._setOpen(section, true);
    this.fit();
  }

  /** Fold and unfold for room (all in one frame: nothing flickers). */
  fit() {
    this.el.classList.remove('squeezed');
    this._reopen();
    this._foldOldest();
    this.el.classList.toggle('squeezed', this._overflows());
  }

  _reopen() {
    const byRecent = [...this.foldedForRoom].sort((a, b) => this.lastUse.get(b) - this.lastUse.get(a));
    for (const section of byRecent) {
      this._setOpen(section, true);
      if (this._overflows()) {
        this._setOpen(section, false); // no room for it; a shorter one may still fit
        continue;
      }
      this.foldedForRoom.delete(section);
    }
  }

  _foldOldest() {
    while (this._overflows()) {
      const open = this.sections.filter((s) => this.isOpen(s));
      if (open.length <= 1) return;
      const oldest = open.reduce((a, b) => (this.lastUse.get(a) <= this.lastUse.get(b) ? a : b));
      this._setOpen(oldest, false);
      this.foldedForRoom.add(oldest);
    }
  }

  _overflows() {
    return this.el.scrollHeight > this.el.clientHeight + 0.5;
  }

  _setOpen(section, open) {
    section.classList.toggle('folded', !open);
    section.querySelector('.fold').setAttribute('aria-expanded', String(open));
  }

  /** For scripts and tests: which sections are open. */
  state() {
    return Object.fromEntries(this.sections.map((s) => [s.dataset.section, this.isOpen(s)]));
  }
}
