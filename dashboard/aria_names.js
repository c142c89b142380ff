// Accessible names the page's widgets lack in BokehJS 3.9 and Panel 1.9, given from what each
// shows (dashboard/aria_names.py says why each is needed). Each wraps one method of a view and
// does nothing (but warn) if that method is not there.
(function () {
  const missing = (name, error) => {
    console.warn(`pedimpact: ${name} not installed`, error)
    window.__pedimpactMissing = [...(window.__pedimpactMissing || []), name]  // for the server
  }
  // prototype()[method] = the original method, then after(view), once
  const after = (name, prototype, methods, then) => {
    try {
      const proto = prototype()
      for (const method of methods) {
        const original = proto[method]
        if (typeof original !== "function") throw new Error(`no method ${method}`)
        if (original.__pedimpact_named) continue
        proto[method] = Object.assign(function (...args) {
          const result = original.apply(this, args)
          then(this)
          return result
        }, {__pedimpact_named: true})
      }
    } catch (error) {
      missing(name, error)
    }
  }
  const text_of = (html) => new DOMParser().parseFromString(html, "text/html").body.textContent

  // 1. A slider's handle (role "slider") named by the slider's title, as it reads on the page.
  after("slider names", () =>
    Bokeh.require("models/widgets/sliders/abstract_slider").AbstractSliderView.prototype,
    ["render", "_update_title"], (view) => {
      const handles = view.shadow_el.querySelectorAll(".noUi-handle")
      const title = (view.model.title || "").trim()
      handles.forEach((handle, i) => {
        if (title) handle.setAttribute("aria-label", handles.length > 1 ? `${title}, ${i + 1}` : title)
      })
    })

  // 2. A card's header button named by its title and telling whether the card is open; the
  // title is drawn in a child's shadow root, which the button's name cannot reach.
  const card_state = (view) => {
    const button = view.shadow_el.querySelector("button.card-header")
    const header = view.model.children[0]
    const html = header && header.children && header.children[0] && header.children[0].text
    if (button == null || typeof html !== "string") return
    button.setAttribute("aria-label", text_of(text_of(html)).trim())  // Panel escapes the HTML
    button.setAttribute("aria-expanded", String(!view.model.collapsed))
  }
  // Panel's bundle loads after this script, and before the document renders
  document.addEventListener("DOMContentLoaded", () => after("card names", () =>
    Bokeh.Models.get("panel.models.layout.Card").prototype.default_view.prototype,
    ["render", "_collapse"], card_state))
})()
