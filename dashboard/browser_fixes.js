// Fixes for BokehJS 3.9 and Panel 1.9 in the page: each skips work whose result is already on
// the page. See dashboard/browser_fixes.py for why each one is needed and what it saves.
// Each wraps one method and does nothing (but warn) if that method is not there.
(function () {
  const install = (name, patch) => {
    try {
      patch()
    } catch (error) {
      console.warn(`pedimpact: ${name} not installed`, error)
    }
  }

  // 1. A stylesheet rewritten with the text it already holds.
  install("stylesheet rewrite skip", () => {
    const proto = Bokeh.require("core/dom").InlineStyleSheet.prototype
    if (Object.hasOwn(proto, "__pedimpact_fixed") || typeof proto._update !== "function") return
    const update = proto._update
    proto._update = function (css) {
      if (this.el.textContent !== css) update.call(this, css)
    }
    proto.__pedimpact_fixed = true
  })

  // 2. A glyph renderer's empty element moved to its glyphs' new bounding box at each paint.
  install("glyph renderer placement skip", () => {
    const proto = Bokeh.require("models/renderers/glyph_renderer").GlyphRendererView.prototype
    if (Object.hasOwn(proto, "__pedimpact_fixed") || typeof proto.update_position !== "function") return
    const update_position = proto.update_position
    proto.update_position = function () {
      const empty = [...this.shadow_el.children].every((child) => child.nodeName === "STYLE")
      if (empty && this.__pedimpact_placed) return
      this.__pedimpact_placed = true
      update_position.call(this)
    }
    proto.__pedimpact_fixed = true
  })

  // 3. A legend's items rebuilt whenever the data of a renderer they show change.
  install("legend rebuild skip", () => {
    const proto = Bokeh.require("models/annotations/legend").LegendView.prototype
    if (Object.hasOwn(proto, "__pedimpact_fixed") || typeof proto._render_items !== "function") return
    const render_items = proto._render_items
    const render = proto.render
    const items_key = (view) =>
      view.model.items
        .map((item) =>
          [item.id, item.visible, view.is_active(item), ...item.get_labels_list_from_label_prop()]
            .join("\u0000"))
        .join("\u0001")
    proto._render_items = function () {
      const key = items_key(this)
      if (!this.__pedimpact_rendering && key === this.__pedimpact_items) return
      this.__pedimpact_items = key
      render_items.call(this)
    }
    proto.render = function () {
      this.__pedimpact_rendering = true // a full render always rebuilds the items
      try {
        render.call(this)
      } finally {
        this.__pedimpact_rendering = false
      }
    }
    proto.__pedimpact_fixed = true
  })

  // 4. The address bar: a new history entry for every slider step (Panel's location sync).
  // Panel's models load after this script, so this one is installed once the page has parsed.
  const URL_DELAY_MS = 300
  const coalesce_url_updates = () => install("address bar update coalescing", () => {
    const Location = Bokeh.Models.get("panel.models.location.Location")
    const proto = Location.prototype.default_view.prototype
    if (Object.hasOwn(proto, "__pedimpact_fixed") || typeof proto._set_url_gated !== "function") return
    proto._set_url_gated = function (url) {
      clearTimeout(this.__pedimpact_url_timer)
      this.__pedimpact_url_timer = setTimeout(() => {
        window.history.replaceState(window.history.state, "", url)
        this.model.href = window.location.href
      }, URL_DELAY_MS)
    }
    proto.__pedimpact_fixed = true
  })
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", coalesce_url_updates, {once: true})
  } else {
    coalesce_url_updates()
  }
})()
