// The page around the WebAssembly build (src/web/main.cpp): canvas size, keys, mouse and touch,
// dropped files, the command box, deep links, downloads, and window.gimbal, the page API.
(function () {
  'use strict';
  const canvas = document.getElementById('canvas');
  const reply = document.getElementById('reply');
  let lastAddress = null;
  let recorder = null;

  function fail(message) {
    const box = document.getElementById('failed');
    box.textContent = 'gimbal-demo cannot run here: ' + message;
    box.style.display = 'block';
    window.gimbal.error = message;
  }

  // The canvas has the window's size in device pixels (devicePixelRatio), so text is sharp and
  // the layout rules hold at the size the student sees.
  function fit() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    if (window.gimbal.started) Module._gimbal_redraw();
  }

  function download(blob, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  function say(text) {
    reply.textContent = text;
    reply.title = text;  // the whole line, where the bar cuts it short
  }

  const call = (name, ret, types, args) => Module.ccall(name, ret, types, args);

  // window.gimbal: for tests and for pages that embed the demo (README, "In a browser").
  window.gimbal = {
    ready: false,    // true once the first frame is drawn
    started: false,  // the WebAssembly runtime is up
    error: '',
    run: (line) => call('gimbal_run', 'string', ['string'], [line]),
    script: (text, name) => call('gimbal_script', 'string', ['string', 'string'],
                                 [text, name || 'script']),
    play: (text, name) => call('gimbal_play', 'string', ['string', 'string'],
                               [text, name || 'script']),
    open: (scene, step) => call('gimbal_open', 'string', ['number', 'number'],
                                [scene, step || 0]),
    loadModel: (name, bytes) => {
      const path = '/dropped/' + name.replace(/[^A-Za-z0-9._-]/g, '_');
      try { FS.mkdir('/dropped'); } catch (e) { /* already there */ }
      FS.writeFile(path, bytes);
      return call('gimbal_load_model', 'string', ['string'], [path]);
    },
    state: () => call('gimbal_state', 'string', [], []),
    layout: () => call('gimbal_layout', 'string', [], []),
    frames: () => Module._gimbal_frames(),
    message: () => call('gimbal_message', 'string', [], []),
    hold: (on) => Module._gimbal_hold(on ? 1 : 0),
  };

  // Deep links: #scene=6&step=3, #mode=split, #order=ZXY (any of them, together).
  function openAddress() {
    const p = new URLSearchParams(location.hash.replace(/^#/, ''));
    const messages = [];
    if (p.has('scene')) {
      const m = window.gimbal.open(parseInt(p.get('scene'), 10) || 0,
                                   parseInt(p.get('step') || '0', 10) || 0);
      if (m) messages.push(m);
    }
    for (const verb of ['mode', 'order']) {
      if (p.has(verb)) {
        const m = window.gimbal.run(verb + ' ' + p.get(verb));
        if (m) messages.push(m);
      }
    }
    if (messages.length) say(messages.join('\n'));
  }

  const mods = (e) => (e.shiftKey ? 1 : 0) | (e.ctrlKey ? 2 : 0) | (e.altKey ? 4 : 0);
  // Keys the demo uses that the browser would otherwise act on (scrolling, focus, its help).
  const taken = new Set(['Space', 'Tab', 'PageUp', 'PageDown', 'Home', 'F1']);
  function onKey(e, down) {
    if (!window.gimbal.started || e.target === document.getElementById('command')) return;
    if (e.ctrlKey || e.metaKey) return;  // the browser's own shortcuts
    call('gimbal_key', null, ['string', 'number', 'number'],
         [e.code, mods(e), down ? (e.repeat ? 1 : 0) : 2]);
    if (taken.has(e.code)) e.preventDefault();
  }
  function press(code) {
    call('gimbal_key', null, ['string', 'number', 'number'], [code, 0, 0]);
    call('gimbal_key', null, ['string', 'number', 'number'], [code, 0, 2]);
  }

  // The mouse as the desktop window has it (app/verbs/pointer_map.h): the left button grabs a
  // ring or the arcball, the right one or Shift + left orbits. Touch: one finger grabs as the
  // left button does, once it has moved 4 pixels (its press at the point where it went down), so
  // that a second finger arriving first makes no grab; two fingers orbit (their midpoint's move)
  // and pinch (zoom, as a wheel's notches: each notch a factor of 0.9 in distance,
  // app/verbs/keymap.h kZoomPerNotch). A second finger ends the first one's grab; a grab starts
  // again only once all are lifted.
  const SLOP = 4;
  const fingers = new Map();
  let pinch = 0, fingerGrab = null, pending = null, twoFingers = false;
  function canvasPoint(e) {
    const r = canvas.getBoundingClientRect();
    return [(e.clientX - r.left) * canvas.width / Math.max(1, r.width),
            (e.clientY - r.top) * canvas.height / Math.max(1, r.height)];
  }
  const pointer = (event, button, shift, [x, y]) =>
    Module._gimbal_pointer(event, button, shift ? 1 : 0, x, y);
  function midpoint() {
    const [a, b] = [...fingers.values()];
    return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2, spread: Math.hypot(a.x - b.x, a.y - b.y) };
  }
  function fingerDown(e) {
    fingers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (fingers.size === 1 && !twoFingers) {
      pending = { id: e.pointerId, x: e.clientX, y: e.clientY, at: canvasPoint(e) };
    } else if (fingers.size === 2) {
      if (fingerGrab !== null) pointer(2, 0, false, canvasPoint(e));
      fingerGrab = pending = null;
      twoFingers = true;
      pinch = midpoint().spread;
    }
  }
  function fingerMove(e) {
    const f = fingers.get(e.pointerId);
    if (!f) return;
    const before = fingers.size === 2 ? midpoint() : null;
    f.x = e.clientX;
    f.y = e.clientY;
    if (pending && pending.id === e.pointerId &&
        Math.hypot(e.clientX - pending.x, e.clientY - pending.y) >= SLOP) {
      pointer(0, 0, false, pending.at);
      fingerGrab = e.pointerId;
      pending = null;
    }
    if (e.pointerId === fingerGrab) pointer(1, 0, false, canvasPoint(e));
    if (before) {
      const now = midpoint();
      if (now.x !== before.x || now.y !== before.y)
        Module._gimbal_drag(now.x - before.x, now.y - before.y);
      if (pinch > 0 && now.spread > 0)
        Module._gimbal_wheel(Math.log(now.spread / pinch) / -Math.log(0.9));
      pinch = now.spread;
    }
  }
  function fingerUp(e) {
    if (!fingers.delete(e.pointerId)) return;
    if (e.pointerId === fingerGrab) pointer(2, 0, false, canvasPoint(e));
    if (e.pointerId === fingerGrab) fingerGrab = null;
    if (pending && pending.id === e.pointerId) pending = null;  // a tap: nothing grabbed
    if (fingers.size === 0) twoFingers = false;
    pinch = 0;
  }
  function setUpPointers() {
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());  // the right drag orbits
    canvas.addEventListener('pointerdown', (e) => {
      canvas.setPointerCapture(e.pointerId);
      if (e.pointerType === 'mouse') pointer(0, e.button, e.shiftKey, canvasPoint(e));
      else fingerDown(e);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (e.pointerType === 'mouse') pointer(1, -1, e.shiftKey, canvasPoint(e));
      else fingerMove(e);
    });
    const up = (e) => {
      if (e.pointerType === 'mouse') pointer(2, e.button, e.shiftKey, canvasPoint(e));
      else fingerUp(e);
    };
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', (e) => {
      if (e.pointerType === 'mouse') pointer(2, 0, false, canvasPoint(e));  // ends a grab
      else fingerUp(e);
    });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      const lines = e.deltaMode === 0 ? e.deltaY / 100 : e.deltaY;
      if (lines) Module._gimbal_wheel(-lines);
    }, { passive: false });
  }

  // A dropped .glb/.gltf goes through the same loader as --model; a .txt plays as a scene.
  function setUpDrop() {
    window.addEventListener('dragover', (e) => e.preventDefault());
    window.addEventListener('drop', async (e) => {
      e.preventDefault();
      for (const file of e.dataTransfer.files) {
        const bytes = new Uint8Array(await file.arrayBuffer());
        let m;
        if (/\.txt$/i.test(file.name)) m = window.gimbal.play(new TextDecoder().decode(bytes), file.name);
        else m = window.gimbal.loadModel(file.name, bytes);
        say(m ? file.name + ': ' + m : '');
      }
    });
  }

  function setUpBar(titles) {
    document.getElementById('prev').onclick = () => press('PageUp');
    document.getElementById('next').onclick = () => press('PageDown');
    document.getElementById('help').onclick = () => press('KeyH');
    const menu = document.getElementById('scenes');
    titles.forEach((t, i) => {
      const o = document.createElement('option');
      o.value = String(i + 1);
      o.textContent = (i + 1) + ' ' + t;
      menu.appendChild(o);
    });
    menu.onchange = () => {
      const n = parseInt(menu.value, 10);
      if (n > 0) say(window.gimbal.open(n, 0));
      menu.value = '0';
      canvas.focus();
    };
    const box = document.getElementById('command');
    box.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter') return;
      const m = window.gimbal.run(box.value);
      say(m);
      if (!m) box.value = '';
    });
  }

  window.Module = {
    canvas: canvas,
    print: (t) => console.log(t),
    printErr: (t) => console.warn(t),
    // A frame was drawn: the page is ready, and its address follows the lecture's steps.
    gimbalPresented: (address) => {
      window.gimbal.ready = true;
      if (address !== lastAddress) {
        lastAddress = address;
        if (address) history.replaceState(null, '', '#' + address);
      }
    },
    gimbalFailed: fail,
    // 0: save the canvas as a PNG; 1 and 2: start and stop recording it to WebM.
    gimbalPageAction: (kind, name) => {
      if (kind === 0) {
        canvas.toBlob((b) => download(b, name), 'image/png');
      } else if (kind === 1 && typeof MediaRecorder !== 'undefined') {
        const chunks = [];
        recorder = new MediaRecorder(canvas.captureStream(30), { mimeType: 'video/webm' });
        recorder.ondataavailable = (e) => chunks.push(e.data);
        recorder.onstop = () => download(new Blob(chunks, { type: 'video/webm' }), name);
        recorder.start();
        say('recording the canvas (Shift+P stops)');
      } else if (kind === 1) {
        say('this browser cannot record (no MediaRecorder)');
      } else if (kind === 2 && recorder) {
        recorder.stop();
        recorder = null;
        say('');
      }
    },
    onRuntimeInitialized: () => {
      window.gimbal.started = true;
      fit();
      window.addEventListener('keydown', (e) => onKey(e, true));
      window.addEventListener('keyup', (e) => onKey(e, false));
      window.addEventListener('resize', fit);
      document.addEventListener('visibilitychange', () => {
        if (!document.hidden) Module._gimbal_redraw();
      });
      // The context comes back after a loss only if the loss event is cancelled.
      canvas.addEventListener('webglcontextlost', (e) => e.preventDefault());
      setUpPointers();
      setUpDrop();
      window.addEventListener('hashchange', () => {
        if (location.hash.replace(/^#/, '') !== lastAddress) openAddress();
      });
    },
    postRun: [() => {
      if (!window.gimbal.started) return;
      setUpBar(call('gimbal_scene_titles', 'string', [], []).split('\n').filter((t) => t));
      openAddress();
    }],
  };
  if (typeof WebAssembly === 'undefined') fail('this browser has no WebAssembly');
  fit();
})();
