// What the module needs of a POSIX system beyond emscripten's own.
//
// The clocks: emscripten's clock_gettime knows the real-time and
// monotonic clocks only. A worker runs one thing at a time, so the time it
// has been running stands for the process's CPU time too: the CPU-time
// clocks read the monotonic clock, and --max-cpu (and --sandbox's default
// CPU limit) stop a run as they do on the command line.
mergeInto(LibraryManager.library, {
  clock_gettime__sig: 'iii',
  clock_gettime__deps: ['emscripten_get_now', '$setErrNo'],
  clock_gettime: function(clk_id, tp) {
    // musl's CLOCK_PROCESS_CPUTIME_ID and CLOCK_THREAD_CPUTIME_ID
    var CPU_CLOCKS = [2, 3];
    var now;
    if (clk_id === {{{ cDefine('CLOCK_REALTIME') }}}) {
      now = Date.now();
    } else if (clk_id === {{{ cDefine('CLOCK_MONOTONIC') }}} ||
               clk_id === {{{ cDefine('CLOCK_MONOTONIC_RAW') }}} ||
               CPU_CLOCKS.indexOf(clk_id) >= 0) {
      now = _emscripten_get_now();
    } else {
      setErrNo({{{ cDefine('EINVAL') }}});
      return -1;
    }
    {{{ makeSetValue('tp', C_STRUCTS.timespec.tv_sec, '(now/1000)|0', 'i32') }}};
    {{{ makeSetValue('tp', C_STRUCTS.timespec.tv_nsec, '((now % 1000)*1000*1000)|0', 'i32') }}};
    return 0;
  },

  // wait4: gfxlab --report runs the script in a forked child; fork always
  // fails here (the page says why), so nothing ever waits for one.
  wait4__sig: 'iiiii',
  wait4__deps: ['$setErrNo'],
  wait4: function(pid, status, options, rusage) {
    setErrNo({{{ cDefine('ECHILD') }}});
    return -1;
  },

  // inotify: gfxlab --watch waits for the script to be saved again. A page
  // has no file to save (the editor's Run is the watch): both calls fail
  // with ENOSYS, and --watch says it cannot watch.
  inotify_init1__sig: 'ii',
  inotify_init1__deps: ['$setErrNo'],
  inotify_init1: function(flags) {
    setErrNo({{{ cDefine('ENOSYS') }}});
    return -1;
  },
  inotify_add_watch__sig: 'iiii',
  inotify_add_watch__deps: ['$setErrNo'],
  inotify_add_watch: function(fd, path, mask) {
    setErrNo({{{ cDefine('ENOSYS') }}});
    return -1;
  },
});
