// Accessible names the page's widgets lack in BokehJS 3.9 and Panel 1.9, given from what each
// shows, and the tabs' keyboard order (dashboard/access_fixes.py says why each is needed). Each wraps one method of a view and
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
          try {
            then(this)
          } catch (error) {  // never the view's own work
            console.warn(`pedimpact: ${name} failed`, error)
          }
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
  // 3. Tab headers before the tab's content in the keyboard order: BokehJS appends the
  // header after the content, which the grid's areas then place above it.
  after("tab order", () => Bokeh.require("models/layouts/tabs").TabsView.prototype,
    ["render"], (view) => {
      const first = [...view.shadow_el.children].find((child) => child.nodeName !== "STYLE"
        && child.nodeName !== "LINK")
      if (view.header_el != null && first != null && first !== view.header_el)
        view.shadow_el.insertBefore(view.header_el, first)
    })

  // 4. A figure's focus ring as clear as the controls' (3 px, dark), not 1 px dotted in light
  // blue: the ring of the canvas that takes the keyboard, drawn inside its edge.
  try {
    const {InlineStyleSheet} = Bokeh.require("core/dom")
    const RING = ".bk-events:focus-visible { outline: 3px solid #1A1A1A; outline-offset: -3px; }"
    const proto = Bokeh.require("models/canvas/canvas").CanvasView.prototype
    const stylesheets = proto.stylesheets
    if (typeof stylesheets !== "function") throw new Error("no method stylesheets")
    if (!stylesheets.__pedimpact_named)
      proto.stylesheets = Object.assign(function () {
        // one sheet per view: a sheet's element sits in one shadow root at a time
        this.__pedimpact_ring ??= new InlineStyleSheet(RING)
        return [...stylesheets.call(this), this.__pedimpact_ring]
      }, {__pedimpact_named: true})
  } catch (error) {
    missing("figure focus ring", error)
  }

  // 5. Escape closes the About box wherever the focus is: Bootstrap listens on the box itself,
  // and its focus trap passes the focus through the document on its way round.
  document.addEventListener("keydown", (event) => {
    const box = document.getElementById("pn-Modal")
    if (event.key !== "Escape" || box == null || !box.classList.contains("show")) return
    const modal = window.bootstrap && bootstrap.Modal.getInstance(box)
    if (modal) modal.hide()
  })

  // Panel's bundle loads after this script, and before the document renders
  document.addEventListener("DOMContentLoaded", () => after("card names", () =>
    Bokeh.Models.get("panel.models.layout.Card").prototype.default_view.prototype,
    ["render", "_collapse"], card_state))
})()
