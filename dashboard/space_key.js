// Space toggles the side view's Play and Pause (dashboard/playback.py, Player) when no
// text field, slider or other button than the playback's own has the keyboard focus: it runs
// the buttons' own browser callbacks (dashboard/playback.js), so nothing is sent to the
// server. A playback button keeps the focus after a click, and Space must then pause, not
// press that button again.
(function () {
  const TYPING = /^(INPUT|TEXTAREA|SELECT|BUTTON)$/
  const PLAYBACK = /^(▶ Play|❚❚ Pause|◀ 1|1 ▶|⟳ Loop)$/  // SideView's button labels
  // the focused element, looked up through the shadow roots Bokeh and Panel draw in
  function focused() {
    let element = document.activeElement
    while (element != null && element.shadowRoot != null && element.shadowRoot.activeElement)
      element = element.shadowRoot.activeElement
    return element
  }
  function model(name) {
    for (const doc of window.Bokeh ? Bokeh.documents : [])
      for (const m of doc._all_models.values()) if (m.name === name) return m
    return null
  }
  document.addEventListener("keydown", (event) => {
    if (event.code !== "Space" || event.repeat || event.ctrlKey || event.altKey || event.metaKey)
      return
    const element = focused()
    const playback = element != null && element.tagName === "BUTTON"
      && PLAYBACK.test(element.textContent.trim())
    if (element != null && !playback && (TYPING.test(element.tagName)
        || element.isContentEditable || element.classList.contains("noUi-handle")))
      return
    const frames = model("frames")
    if (frames == null) return
    const playing = frames.__pedimpact != null && frames.__pedimpact.playing
    const button = model(playing ? "pause" : "play")
    if (button == null) return
    event.preventDefault()  // no page scroll
    for (const callback of button.js_event_callbacks.button_click ?? []) callback.execute(button)
  })
})()
