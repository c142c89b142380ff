// Playback of the side view in the browser (dashboard/playback.py, Player): a CustomJS
// body with args frames, poses, body, head, cg, trace, clock, slider, loop, speed (the Select
// of the playback speed), mode, step and duration_ms. Frame i of `frames`/`poses` is copied into the display sources;
// nothing is sent to the server (the frame slider, loop and speed are not synced).
const state = frames.__pedimpact || (frames.__pedimpact = {playing: false, index: null, painted: 0})
const n = frames.data.time_text.length
const k = poses.data.x.length / n
const rate = () => Number(speed.value) || 1  // playback speed, times that of duration_ms
function segments(values, i) {
  const out = []
  for (let s = i * k; s < (i + 1) * k; s += 2) out.push([values[s], values[s + 1]])
  return out
}
function clock_text(i) {
  // the server's text is for 1×: its slowness factor is redone for the chosen speed
  const text = frames.data.time_text[i]
  const r = rate()
  if (r === 1) return text
  return text.replace(/\d+× slower/, `${Math.round(frames.data.slowness[i] / r)}× slower`)
}
function show(i) {
  i = Math.max(0, Math.min(n - 1, Math.round(i)))
  state.index = i
  const d = frames.data
  body.data.xs = segments(poses.data.x, i)
  body.data.ys = segments(poses.data.y, i)
  body.data.colour = body.data.xs.map(() => d.body_colour[i])
  head.data.x = [d.head_x[i]]
  head.data.y = [d.head_y[i]]
  cg.data.x = [d.cg_x[i]]
  cg.data.y = [d.cg_y[i]]
  trace.data.x = Array.from(d.head_x.slice(0, i + 1))
  trace.data.y = Array.from(d.head_y.slice(0, i + 1))
  clock.data.text = [clock_text(i)]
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
if (mode === 'speed') {  // the clock's slowness factor follows at once, even when paused
  if (!state.playing) show(state.index ?? n - 1)
  return
}
if (mode === 'step') {  // one frame back (step -1) or forward (+1); stops a playback
  const from = state.index === null ? n - 1 : state.index
  stop()
  show(from + step)
  slider.value = state.index
  return
}
if (state.playing) return
state.playing = true
// the position [frames] advances with the time since the last paint at the chosen speed, so
// that a change of speed or a loop takes effect from where the playback is
let position = (state.index === null || state.index >= n - 1) ? 0 : state.index
let last = null
function tick(now) {
  if (!state.playing) return
  state.painted += 1
  // rAF time stamps can precede the first one by a little: never step backwards
  if (last !== null) position += Math.max(0, now - last) / duration_ms * (n - 1) * rate()
  last = now
  if (position >= n - 1 && loop.active) {
    if (state.index !== n - 1) show(n - 1)  // the head contact is shown before the restart
    else position = 0
  }
  const i = Math.min(n - 1, Math.floor(position))
  if (i !== state.index) show(i)
  if (i >= n - 1 && !loop.active) {
    stop()
    return
  }
  requestAnimationFrame(tick)
}
show(position)
requestAnimationFrame(tick)
