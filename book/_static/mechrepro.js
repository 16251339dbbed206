// A link to a claim row or a glossary term inside a closed <details> opens it, so the target is seen.
(function () {
  function openTarget() {
    var id = decodeURIComponent(window.location.hash.slice(1));
    if (!id) return;
    var el = document.getElementById(id);
    if (!el) return;
    for (var e = el.parentElement; e; e = e.parentElement) {
      if (e.tagName === "DETAILS") e.open = true;
    }
    el.scrollIntoView({block: "center"});
  }
  window.addEventListener("hashchange", openTarget);
  document.addEventListener("DOMContentLoaded", openTarget);
})();

// A glossary term shows its definition on hover (its title) and, where there is no hover (a phone), on the
// first tap: a box at the bottom of the screen with the definition and a link to the glossary entry.
(function () {
  if (!window.matchMedia || !window.matchMedia("(hover: none)").matches) return;
  var box = null;
  function close() { if (box) { box.remove(); box = null; } }
  document.addEventListener("click", function (ev) {
    var a = ev.target.closest ? ev.target.closest("a.mr-term") : null;
    if (box && box.contains(ev.target)) return;
    if (!a || !a.title || (box && box.dataset.term === a.href)) { close(); return; }
    ev.preventDefault();
    close();
    box = document.createElement("div");
    box.className = "mr-term-box";
    box.setAttribute("role", "dialog");
    box.dataset.term = a.href;
    var text = document.createElement("p");
    text.textContent = a.title;
    var link = document.createElement("a");
    link.href = a.href;
    link.textContent = "Glossary entry";
    box.appendChild(text);
    box.appendChild(link);
    document.body.appendChild(box);
  });
})();
