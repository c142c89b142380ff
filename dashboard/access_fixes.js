// Accessible names and keyboard use the page's widgets lack in BokehJS 3.9 and Panel 1.9
// (dashboard/access_fixes.py says why each is needed, by the same numbers). Each wraps one
// method of a view and does nothing (but warn) if that method is not there.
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
  // 3. Tabs: the headers before the tab's content in the keyboard order: BokehJS appends the
  // header after the content, which the grid's areas then place above it.
  after("tab order", () => Bokeh.require("models/layouts/tabs").TabsView.prototype,
    ["render"], (view) => {
      const first = [...view.shadow_el.children].find((child) => child.nodeName !== "STYLE"
        && child.nodeName !== "LINK")
      if (view.header_el != null && first != null && first !== view.header_el)
        view.shadow_el.insertBefore(view.header_el, first)
    })

  // 3, continued. Tabs that the keyboard can choose: BokehJS's tab headers are divs that Tab
  // reaches but only a click chooses. They become a tab list: Enter or Space chooses the focused
  // tab, the arrow keys move along the row, each tells whether it is the open one.
  const tab_keys = {ArrowLeft: -1, ArrowRight: 1, ArrowUp: -1, ArrowDown: 1}
  after("tab keys", () => Bokeh.require("models/layouts/tabs").TabsView.prototype,
    ["_update_headers"], (view) => {
      view.headers_wrapper_el.setAttribute("role", "tablist")
      view.header_els.forEach((header, i) => {
        header.setAttribute("role", "tab")
        header.setAttribute("aria-selected", String(i === view.model.active))
        header.addEventListener("keydown", (event) => {
          if (event.key === "Enter" || event.key === " ") {
            event.preventDefault()
            event.stopPropagation()  // not the page's Space, which plays the side view
            if (!view.model.disabled && !view.model.tabs[i].disabled) view.change_active(i)
          } else if (event.key in tab_keys) {
            event.preventDefault()
            const count = view.header_els.length
            view.header_els[(i + tab_keys[event.key] + count) % count].focus()
          }
        })
      })
    })
  // The open tab's header selected; the hidden tabs inert, out of the keyboard's reach: Panel
  // hides a tab with `visibility: hidden`, which a pane inside it can undo for its own element
  // (its HTML pane sets `visibility: visible` when it redraws), leaving a scroll box in a
  // hidden tab a Tab stop. Panel's Tabs has its own `update_active` (installed below).
  const tab_state = (view) => {
    view.header_els.forEach((header, i) =>
      header.setAttribute("aria-selected", String(i === view.model.active)))
    view.child_views.forEach((child, i) => { child.el.inert = i !== view.model.active })
  }
  after("tab states", () => Bokeh.require("models/layouts/tabs").TabsView.prototype,
    ["update_active"], tab_state)

  // 4. A figure's canvas out of the keyboard's order: BokehJS makes it a Tab stop for the
  // keys of its editing and selection tools, which the page's figures do not have, so the
  // stop did nothing and had no name but the text drawn in it. Its tool buttons stay stops.
  after("figure canvas", () => Bokeh.require("models/canvas/canvas").CanvasView.prototype,
    ["render"], (view) => {
      view.events_el.tabIndex = -1
    })

  // 5. The About box as a modal dialog: the focus moves into it when it opens, Tab and
  // Shift+Tab go round its own controls (through the shadow roots its content is drawn in,
  // which Bootstrap's focus trap cannot see into), Escape closes it wherever the focus is, and
  // the focus goes back to the control that had it before, the About button.
  const deep_focus = () => {
    let element = document.activeElement
    while (element && element.shadowRoot && element.shadowRoot.activeElement)
      element = element.shadowRoot.activeElement
    return element
  }
  const TABBABLE = "a[href], button, input, select, textarea, [tabindex]"
  const tabbable = (root) => {  // in the keyboard's order, shadow roots included
    const found = []
    const visit = (node) => {
      for (const element of node.children) {
        if (element.matches(TABBABLE) && element.tabIndex >= 0 && !element.disabled
            && element.checkVisibility({checkVisibilityCSS: true})) found.push(element)
        if (element.shadowRoot) visit(element.shadowRoot)
        visit(element)
      }
    }
    visit(root)
    return found
  }
  const about_box = () => {
    const box = document.getElementById("pn-Modal")
    return box != null && box.classList.contains("show") ? box : null
  }
  let before_about = null  // the control to give the focus back to: the About button
  document.addEventListener("show.bs.modal", (event) => {
    if (event.target.id === "pn-Modal") before_about = deep_focus()
  })
  document.addEventListener("shown.bs.modal", (event) => {
    const first = tabbable(event.target)[0]
    if (event.target.id === "pn-Modal" && first) first.focus()
  })
  // as soon as the box starts to close (once Bootstrap's own trap has let go, after this
  // event), not once it is hidden: the focus is never left inside a hidden box
  document.addEventListener("hide.bs.modal", (event) => {
    if (event.target.id !== "pn-Modal" || before_about == null) return
    const back = before_about
    before_about = null
    setTimeout(() => { if (back.isConnected) back.focus() })
  })
  document.addEventListener("keydown", (event) => {
    const box = about_box()
    if (box == null) return
    if (event.key === "Escape") {
      const modal = window.bootstrap && bootstrap.Modal.getInstance(box)
      if (modal) modal.hide()
    } else if (event.key === "Tab" && !event.altKey && !event.ctrlKey && !event.metaKey) {
      const stops = tabbable(box)
      if (stops.length === 0) return
      const at = stops.indexOf(deep_focus())
      const last = stops.length - 1
      const next = event.shiftKey ? (at <= 0 ? last : null) : (at === -1 || at === last ? 0 : null)
      if (next !== null) {  // round the box's ends; the browser moves the focus inside it
        event.preventDefault()
        stops[next].focus()
      }
    }
  })

  // 6. The "?" help icons, Panel's TooltipIcon and the description of a Bokeh input (such as a
  // select), shown on hover only: each becomes a button that Tab reaches, named after the
  // control it helps with and described by its help text (a hidden copy in its own shadow
  // root: the tooltip is drawn elsewhere in the page), that shows the tooltip while it has the
  // focus (Enter or Space show and hide it, Escape hides it) and says so in `aria-expanded`.
  const help_text = (tooltip) => {
    const content = tooltip.content  // a string, or an HTML model holding a list of them
    const parts = typeof content === "string" ? [content] : [].concat(content?.html ?? [])
    return text_of(parts.filter((part) => typeof part === "string").join(" ")).trim()
  }
  const label_of = (model) => {
    if (model == null) return ""
    if (typeof model.title === "string" && model.title.trim()) return model.title.trim()
    if (typeof model.label === "string" && model.label.trim()) return model.label.trim()
    if (Array.isArray(model.labels) && model.labels.length === 1) return model.labels[0]
    if (typeof model.text === "string") return text_of(text_of(model.text)).trim()
    return ""
  }
  const neighbour_label = (view) => {  // a TooltipIcon's: the nearest labelled one before it
    const siblings = view.parent && view.parent.model.children
    if (!Array.isArray(siblings)) return ""
    for (let i = siblings.indexOf(view.model) - 1; i >= 0; i--) {
      const label = label_of(siblings[i])
      if (label) return label
    }
    return ""
  }
  const make_help = (view, tooltip, subject) => {
    const icon = view.shadow_el.querySelector(".bk-description")
    if (icon == null || tooltip == null || icon.hasAttribute("aria-describedby")) return
    const text = document.createElement("span")
    text.id = "pedimpact-help"
    text.hidden = true
    text.textContent = help_text(tooltip)
    icon.after(text)
    icon.setAttribute("role", "button")
    icon.setAttribute("tabindex", "0")
    icon.setAttribute("aria-label", subject ? `Help: ${subject}` : "Help")
    icon.setAttribute("aria-describedby", text.id)
    // an input's own label holds its icon: the input keeps its title alone as its name
    if (view.input_el != null && subject) view.input_el.setAttribute("aria-label", subject)
    icon.setAttribute("aria-expanded", "false")
    const show = (visible) => tooltip.setv({visible})
    view.__pedimpact_help_icon = icon  // a new icon at each render, one listener per view
    if (!view.__pedimpact_help_watched) {
      view.__pedimpact_help_watched = true
      view.on_change(tooltip.properties.visible, () =>
        view.__pedimpact_help_icon.setAttribute("aria-expanded", String(tooltip.visible)))
    }
    icon.addEventListener("focus", () => show(true))
    icon.addEventListener("blur", () => show(false))
    icon.addEventListener("keydown", (event) => {
      if (event.key === "Escape" && tooltip.visible) {
        event.stopPropagation()  // only the tooltip, not the About box around it
        show(false)
      } else if (event.key === "Enter" || event.key === " ") {
        event.preventDefault()
        event.stopPropagation()  // not the page's Space, which plays the side view
        show(!tooltip.visible)
      }
    })
  }
  // 7. The plots' tool buttons (pan, zoom, reset): divs that Tab reaches and Enter presses,
  // announced as buttons, the toggled ones with whether they are on; Space presses them too.
  // Each is named after its tool and its plot, "Pan (Where: head contact C_h)": by the tool
  // alone, the four plots' buttons had the same names. In the "⋯" menu (8) a tool is a menu
  // item, a toggled one a checkbox item.
  const plot_name = (view) => {  // the accessible name of the figure a view is drawn in
    for (let up = view; up != null; up = up.parent) {
      const name = up.model.html_attributes?.["aria-label"]
      if (name) return name
    }
    return ""
  }
  const named = (what, view) => {
    const plot = plot_name(view)
    return plot ? `${what} (${plot})` : what
  }
  const tool_state = (view) => {
    const toggles = view.model.type === "OnOffButton"  // a ClickButton is one too, in BokehJS
    const in_bar = view.parent != null && view.el.parentNode === view.parent.shadow_el
    const on = String(view.model.tool.active)
    view.el.setAttribute("role", in_bar ? "button" : toggles ? "menuitemcheckbox" : "menuitem")
    view.el.removeAttribute("aria-pressed")
    view.el.removeAttribute("aria-checked")
    if (toggles) view.el.setAttribute(in_bar ? "aria-pressed" : "aria-checked", on)
  }
  after("tool buttons", () => Bokeh.require("models/tools/tool_button").ToolButtonView.prototype,
    ["render"], (view) => {
      view.el.setAttribute("aria-label", named(view.model.tooltip ?? view.model.tool.tooltip, view))
      tool_state(view)
      if (view.el.__pedimpact_space || typeof view.tap !== "function") return
      view.el.__pedimpact_space = true
      view.el.addEventListener("keydown", (event) => {
        if (event.key !== " ") return
        event.preventDefault()
        event.stopPropagation()  // not the page's Space, which plays the side view
        view.tap()
      })
    })
  after("tool states", () =>
    Bokeh.require("models/tools/on_off_button").OnOffButtonView.prototype,
    ["render", "_toggle_active"], tool_state)

  // 8. The toolbar's "⋯", which Enter opens into a menu of the tools that do not fit: a menu
  // button named "More tools" and its plot, saying whether its menu is open. Enter, Space or
  // the down arrow open the menu with the focus on its first item (the up arrow: its last);
  // the arrow keys, Home and End move along it; Escape closes it and gives the focus back to
  // "More tools", and so does Tab, which then goes on from there. The menu stays open when an
  // item is pressed (as with the mouse), so that a zoom can be pressed again. In its menu, the
  // tools get the controls' 3 px dark focus ring, not BokehJS's 1 px light one (2.8:1 on
  // white), by one rule more in the menu's stylesheets.
  const MENU_RING = ":host > :not(.bk-divider):focus-visible {"
    + " outline: 3px solid #1A1A1A !important; outline-offset: -3px; }"
  const menu_items = (menu) => [...menu.shadow_el.children].filter((el) =>
    (el.getAttribute("role") || "").startsWith("menuitem"))
  const menu_state = (view) => {
    const menu = view._overflow_menu
    menu.el.setAttribute("role", "menu")
    menu.el.setAttribute("aria-label", named("More tools", view))
    menu.el.setAttribute("aria-orientation", menu.orientation)
    view._overflow_el?.setAttribute("aria-expanded", String(menu.is_open))
    view.tool_button_views.forEach(tool_state)
  }
  const open_menu = (view, last) => {
    if (!view._overflow_menu.is_open) view.toggle_menu()
    const items = menu_items(view._overflow_menu)
    items[last ? items.length - 1 : 0]?.focus()
  }
  const menu_keys = {ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1}
  const watch_menu = (view) => {
    const menu = view._overflow_menu
    if (menu.__pedimpact_watched) return
    menu.__pedimpact_watched = true
    menu.extra_styles.push(MENU_RING)  // a public option of BokehJS's context menu
    for (const method of ["show", "hide"]) {  // this menu's own, not every context menu's
      const original = menu[method]
      menu[method] = function (...args) {
        const result = original.apply(this, args)
        try {
          menu_state(view)
        } catch (error) {
          console.warn("pedimpact: toolbar menu state failed", error)
        }
        return result
      }
    }
    menu.el.addEventListener("keydown", (event) => {
      const items = menu_items(menu)
      const at = items.indexOf(menu.shadow_el.activeElement)
      const back = () => { if (view._overflow_el?.isConnected) view._overflow_el.focus() }
      if (event.key in menu_keys || event.key === "Home" || event.key === "End") {
        event.preventDefault()
        const count = items.length
        const next = event.key === "Home" ? 0 : event.key === "End" ? count - 1
          : (at + menu_keys[event.key] + count) % count
        items[next]?.focus()
      } else if (event.key === "Escape") {
        event.stopPropagation()  // only the menu, not a dialog around it
        back()
        menu.hide()
      } else if (event.key === "Tab") {  // the browser moves the focus on from "More tools"
        back()
        menu.hide()
      }
    })
  }
  after("toolbar overflow", () => Bokeh.require("models/tools/toolbar").ToolbarView.prototype,
    ["render"], (view) => {
      const more = view._overflow_el
      if (more == null) return
      more.setAttribute("role", "button")
      more.setAttribute("aria-label", named("More tools", view))
      more.setAttribute("aria-haspopup", "menu")
      watch_menu(view)
      menu_state(view)
      more.addEventListener("keydown", (event) => {
        if (event.key === "Enter") {  // BokehJS's own listener has opened or closed it
          if (view._overflow_menu.is_open) open_menu(view, false)
        } else if (event.key === " " || event.key === "ArrowDown" || event.key === "ArrowUp") {
          event.preventDefault()
          event.stopPropagation()  // not the page's Space, which plays the side view
          open_menu(view, event.key === "ArrowUp")
        }
      })
    })
  // the tools moved between the toolbar and its menu (as the toolbar's size allows)
  after("toolbar menu items", () => Bokeh.require("models/tools/toolbar").ToolbarView.prototype,
    ["_after_render"], menu_state)

  // 9. A choice of buttons (such as the speed unit's m/s, km/h, mph) tells which one is
  // chosen: BokehJS marks it by its colour alone; each button says whether it is pressed.
  after("choice states", () =>
    Bokeh.require("models/widgets/radio_button_group").RadioButtonGroupView.prototype,
    ["_update_active"], (view) => view._buttons.forEach((button, i) =>
      button.setAttribute("aria-pressed", String(view.model.active === i))))

  after("input help", () => Bokeh.require("models/widgets/input_widget").InputWidgetView.prototype,
    ["render"], (view) => make_help(view, view.model.description, label_of(view.model)))

  // Panel's bundle loads after this script, and before the document renders
  document.addEventListener("DOMContentLoaded", () => {
    after("card names", () =>
      Bokeh.Models.get("panel.models.layout.Card").prototype.default_view.prototype,
      ["render", "_collapse"], card_state)
    after("panel tab states", () =>
      Bokeh.Models.get("panel.models.tabs.Tabs").prototype.default_view.prototype,
      ["update_active"], tab_state)
    after("help icons", () =>
      Bokeh.Models.get("panel.models.widgets.TooltipIcon").prototype.default_view.prototype,
      ["render"], (view) => make_help(view, view.model.description, neighbour_label(view)))
  })
})()
