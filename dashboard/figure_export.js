// Saves one figure of the page for slides (dashboard/exports.py): a CustomJS body with args
// figures (name -> figure), choice (the Select of the figure), chosen (the name of the
// figure to save, for a figure's own toolbar button; null: the Select's), format ('png' or
// 'svg'), saved_keys (the names of the legends shown in a saved image only).
// PNG at SCALE times the screen's pixels (BokehJS exports at window.devicePixelRatio, which
// is raised for the export only), SVG as vectors; saved at once, no prompt, under the name
// file_name of dashboard/exports.py gives: pedimpact_WHAT_INPUTS.EXT, INPUTS being the part
// of the name the server keeps in choice.tags. A plot is saved with the pins' key, when there
// are pins, and with the entries the page names once in the other plots' keys (its lines'
// key: the current curve, the grey bands, the hatching, the regions struck, the bands).
const SCALE = 2
const what = chosen ?? choice.value
const figure = figures[what]
const view = figure == null ? null : Bokeh.index.find_one(figure)
if (view == null) return
// The pins' key and the other plots' entries (dashboard/plots.py PIN_KEY and SAVED_KEY),
// hidden on the page, are shown for the save when they name something drawn: the image
// keeps its size and its frame makes room for the keys, then all is as it was.
const keys = [...figure.below, ...figure.right].filter(
  (item) => saved_keys.includes(item.name) && item.items.some(
    (entry) => entry.visible && entry.renderers[0].data_source.get_length() > 0))
// A legend the page's CSS leaves out in this window (the side view's key for a phone, or the
// one for wider windows) is left out of the image too: BokehJS would draw it off the image.
const unseen = [...figure.right, ...figure.below].filter(
  (item) => item.type === "Legend" && item.visible &&
    view.renderer_views.get(item)?.el.getClientRects().length === 0)
const saved = () => {
  const own = Object.getOwnPropertyDescriptor(window, "devicePixelRatio")
  const screen = window.devicePixelRatio || 1
  try {
    if (format === "png")
      Object.defineProperty(window, "devicePixelRatio", {get: () => SCALE * screen, configurable: true})
    return view.export(format, true)
  } finally {
    if (own != null) Object.defineProperty(window, "devicePixelRatio", own)
    else delete window.devicePixelRatio
    for (const key of keys) key.visible = false
    for (const legend of unseen) legend.visible = true
  }
}
const painted = () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))
for (const key of keys) key.visible = true
for (const legend of unseen) legend.visible = false
const inputs = choice.tags.length ? choice.tags[0] : "default"
const name = `pedimpact_${what}_${inputs}.${format}`
;(keys.length ? painted() : Promise.resolve()).then(saved).then((layer) => layer.to_blob()).then((blob) => {
  const link = document.createElement("a")
  link.href = URL.createObjectURL(blob)
  link.download = name
  link.dispatchEvent(new MouseEvent("click"))
  setTimeout(() => URL.revokeObjectURL(link.href), 60_000)
})
