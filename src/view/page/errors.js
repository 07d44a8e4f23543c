// hexcmap view: collects the page's errors into #hexcmap-errors (shown in
// the panel, and read by the browser test through the DOM).  Inlined first,
// before three.js, so that an error anywhere is caught.
(function () {
  'use strict';
  var errors = [];
  function show() {
    var el = document.getElementById('hexcmap-errors');
    if (!el) return;
    el.textContent = errors.join('\n');
    el.hidden = errors.length === 0;
  }
  window.hexcmapError = function (message) {
    errors.push(String(message));
    show();
    var status = document.getElementById('hexcmap-status');
    if (status) status.setAttribute('data-errors', String(errors.length));
  };
  window.addEventListener('error', function (e) {
    window.hexcmapError('error: ' + e.message + (e.filename ? ' (' + e.filename + ':' + e.lineno + ')' : ''));
  });
  window.addEventListener('unhandledrejection', function (e) {
    window.hexcmapError('unhandled rejection: ' + (e.reason && e.reason.message ? e.reason.message : e.reason));
  });
  var original = console.error;
  console.error = function () {
    window.hexcmapError('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
  document.addEventListener('DOMContentLoaded', show);
})();
