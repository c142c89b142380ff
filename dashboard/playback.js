// Playback of the side view in the browser (dashboard/animation.py, SideView): a CustomJS
// body with args frames, poses, body, head, cg, trace, clock, slider, mode and duration_ms.
// Frame i of `frames`/`poses` is copied into the display sources; nothing is sent to the
// server (the frame slider is not synced).
const state = frames.__pedimpact || (frames.__pedimpact = {playing: false, index: null, painted: 0})
const n = frames.data.time_text.length
const k = poses.data.x.length / n
function segments(values, i) {
  const out = []
  for (let s = i * k; s < (i + 1) * k; s += 2) out.push([values[s], values[s + 1]])
  return out
}
function show(i) {
  i = Math.max(0, Math.min(n - 1, Math.round(i)))
  state.index = i
  const d = frames.data
  body.data.xs = segments(poses.data.x, i)
  body.data.ys = segments(poses.data.y, i)
  head.data.x = [d.head_x[i]]
  head.data.y = [d.head_y[i]]
  cg.data.x = [d.cg_x[i]]
  cg.data.y = [d.cg_y[i]]
  trace.data.x = Array.from(d.head_x.slice(0, i + 1))
  trace.data.y = Array.from(d.head_y.slice(0, i + 1))
  clock.data.text = [d.time_text[i]]
  for (const source of [body, head, cg, trace, clock]) source.change.emit()
  if (state.playing && i % HANDLE_EVERY === 0) move_handle(i)
}
// While playing, only the slider's handle and value text move, every HANDLE_EVERY frames:
// setting the model's value (not synced to the server, so it sends nothing) rebuilds the
// whole slider, which halved the frame rate, and even the handle alone at every frame cost
// a quarter of it. The model follows when the playback stops.
const HANDLE_EVERY = 4
function move_handle(i) {
  if (state.slider_view == null || !state.slider_view.el.isConnected)
    state.slider_view = Bokeh.index.find_one(slider)  // a search of every view: once
  const view = state.slider_view
  if (view == null || view._noUiSlider == null) return
  view._noUiSlider.set(i, false)
  const value = view.title_el.querySelector('.bk-slider-value')
  if (value != null) value.textContent = view.pretty(i)
}
function stop() {
  state.playing = false
  if (state.index !== null) slider.value = state.index
}
state.show = show
if (mode === 'frames') {  // new frames from the server, which shows their last one
  if (!state.playing) {
    state.index = n - 1
    slider.value = n - 1
  }
  return
}
if (mode === 'pause') {
  stop()
  return
}
if (mode === 'scrub') {
  if (!state.playing && Math.round(slider.value) !== state.index) show(slider.value)
  return
}
if (state.playing) return
state.playing = true
let first = (state.index === null || state.index >= n - 1) ? 0 : state.index
const start = performance.now() - first / (n - 1) * duration_ms
function tick(now) {
  if (!state.playing) return
  state.painted += 1
  // rAF time stamps can precede performance.now() at the start: clamp to frame 0
  const i = Math.max(0, Math.min(n - 1, Math.floor((now - start) / duration_ms * (n - 1))))
  if (i !== state.index) show(i)
  if (i >= n - 1) {
    stop()
    return
  }
  requestAnimationFrame(tick)
}
show(first)
requestAnimationFrame(tick)
