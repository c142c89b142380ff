// Runs before the page's document renders. The server has read the page's link from its
// request already (dashboard/links.py) and puts the checked link in the address bar once the
// page is shown. Panel's Location model would send the raw query back to the server, whose
// parser raises on values such as "²" or 5,000 digits; so a query holding anything but
// short plain-ASCII values is taken out of the address bar first.
;(() => {
  const MAX_VALUE_CHARS = __MAX_VALUE_CHARS__ // dashboard/links.py
  const query = window.location.search.slice(1)
  if (!query) return
  let safe = true
  try {
    for (const [key, value] of new URLSearchParams(query)) {
      if (!/^[\x20-\x7e]*$/.test(key + value) || value.length > MAX_VALUE_CHARS) safe = false
    }
  } catch (error) {
    safe = false
  }
  if (!safe) {
    window.history.replaceState(window.history.state, "", window.location.pathname)
  }
})()
