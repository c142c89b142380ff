// The page's link in the address bar: run in the browser whenever the server sends the
// state's query string (the hidden "link" input's value). Once the inputs have rested for
// 300 ms the current history entry is replaced, so Back does not walk through a drag.
clearTimeout(window.__pedimpactLinkTimer)
window.__pedimpactLinkTimer = setTimeout(() => {
  const query = cb_obj.value
  const url = window.location.pathname + (query ? "?" + query : "") + window.location.hash
  window.history.replaceState(window.history.state, "", url)
}, 300)
