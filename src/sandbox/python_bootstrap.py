# The Python sandbox bootstrap: what `python3 -I -S -B -c <this>` runs in a worker forked from
# the zygote (docs/sandbox.md, "Python plans"). Imports everything a plan may use while files
# can still be opened, installs the seccomp filter the worker built (fd 5), an audit hook that
# names forbidden operations, then runs the plan in the NSP paper's form:
#   solve_problem(create_graph(), args)
# and writes one JSON object per line to the result fd (3). The parent trusts none of it.
# Note: no decorators or at-signs in this file (it is embedded with CMake's configure_file).
import sys

sys.path.append("/usr/lib/python3/dist-packages")
import os
import time

# The worker's only environment entry asked glibc for huge-page heaps (read by ld.so at start,
# see src/sandbox/huge_heap.hpp); the plan sees an empty environment.
os.environ.pop("GLIBC_TUNABLES", None)

T0 = time.perf_counter()
RESULT_FD, PROGRAM_FD, FILTER_FD = 3, 4, 5
STAGE = "setup"

import json


def emit(obj):
    data = (json.dumps(obj, ensure_ascii=True) + "\n").encode("ascii")
    while data:
        n = os.write(RESULT_FD, data)
        data = data[n:]


def setup_failed(message):
    emit({"t": "setup_failed", "message": message})
    os._exit(121)


# 1. The modules plans use, imported now: after the filter no file can be opened.
import abc, array, bisect, builtins, collections, collections.abc, copy, dataclasses, decimal
import enum, fractions, functools, heapq, itertools, math, numbers, operator, pprint, queue
import random, re, statistics, string, textwrap, traceback, types, typing, warnings
import encodings.ascii, encodings.latin_1, encodings.utf_8

try:
    import networkx
    import networkx.algorithms.approximation
    import networkx.algorithms.approximation.traveling_salesman
except Exception as e:  # noqa: BLE001
    setup_failed("cannot import networkx (install python3-networkx): %r" % (e,))

import ctypes


def read_fd(fd):
    chunks = []
    while True:
        b = os.read(fd, 1 << 20)
        if not b:
            break
        chunks.append(b)
    os.close(fd)
    return b"".join(chunks)


program_bytes = read_fd(PROGRAM_FD)
bpf = read_fd(FILTER_FD)

# Warnings print their source line through linecache (a file read): print without it.
def show_warning(message, category, filename, lineno, file=None, line=None):
    try:
        sys.stderr.write("%s:%s: %s: %s\n" % (filename, lineno, category.__name__, message))
    except Exception:  # noqa: BLE001
        pass


warnings.showwarning = show_warning

# 2. Not dumpable again (execve reset it), then the seccomp filter. no_new_privs was set by the
#    worker before execve and survives it.
libc = ctypes.CDLL(None, use_errno=True)
libc.prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_void_p, ctypes.c_ulong, ctypes.c_ulong]
libc.prctl.restype = ctypes.c_int
if libc.prctl(4, 0, None, 0, 0) != 0:  # PR_SET_DUMPABLE
    setup_failed("PR_SET_DUMPABLE failed")
if len(bpf) == 0 or len(bpf) % 8 != 0:
    setup_failed("the seccomp filter from the worker is malformed")


class SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]


filter_buf = ctypes.create_string_buffer(bpf, len(bpf))
prog = SockFprog(len(bpf) // 8, ctypes.cast(filter_buf, ctypes.c_void_p))
if libc.prctl(22, 2, ctypes.cast(ctypes.pointer(prog), ctypes.c_void_p), 0, 0) != 0:  # PR_SET_SECCOMP, FILTER
    setup_failed("installing the seccomp filter failed (errno %d)" % ctypes.get_errno())
if libc.prctl(21, 0, None, 0, 0) != 2:  # PR_GET_SECCOMP
    setup_failed("the seccomp filter is not active")
del libc, prog, filter_buf, SockFprog, bpf
for name in [m for m in sys.modules if m == "ctypes" or m.startswith("ctypes.") or m == "_ctypes"]:
    del sys.modules[name]
del ctypes

# 3. The audit hook: names what the filter would kill the interpreter for (files, sockets,
#    processes, signals, ctypes), so the model hears "open('/etc/passwd') is forbidden", not just
#    "killed". The filter stays the boundary; the hook is the explanation.
FORBIDDEN_EXACT = {"open", "mmap.__new__", "resource.setrlimit", "resource.prlimit",
                   "signal.pthread_kill", "_thread.start_new_thread", "sys.remote_exec",
                   "builtins.breakpoint", "pdb.Pdb"}
FORBIDDEN_PREFIXES = ("os.", "socket.", "subprocess.", "ctypes.", "shutil.", "fcntl.", "glob.",
                      "tempfile.", "sqlite3.", "pty.", "syslog.", "webbrowser.", "urllib.",
                      "http.", "ftplib.", "smtplib.", "poplib.", "imaplib.", "nntplib.",
                      "telnetlib.", "msvcrt.", "winreg.", "_winapi.")
FORBIDDEN_MODULES = {"ctypes", "_ctypes", "socket", "subprocess", "multiprocessing", "threading",
                     "_thread", "mmap", "fcntl", "resource", "pty", "shutil", "tempfile",
                     "urllib", "http", "asyncio", "signal", "ssl", "select", "selectors",
                     "concurrent", "pathlib", "io", "_io", "posix", "os", "faulthandler"}
plan_source_lines = []


def plan_line_now():
    f = sys._getframe(1)
    while f is not None:
        if f.f_code.co_filename == "<plan>":
            return f.f_lineno
        f = f.f_back
    return 0


def forbidden(event, detail):
    emit({"t": "forbidden", "event": event, "detail": detail[:300], "stage": STAGE,
          "line": plan_line_now()})
    try:
        sys.stdout.flush()
    except Exception:  # noqa: BLE001
        pass
    os._exit(126)


def audit(event, args):
    if STAGE == "setup":
        return
    if event == "import":
        name = args[0] if args else None
        if not isinstance(name, str):
            return
        if name.split(".")[0] in FORBIDDEN_MODULES:
            forbidden("import " + name, name)
        if name in sys.builtin_module_names:
            return  # compiled into the interpreter: needs no file
        raise ImportError("module '%s' is not available in the sandbox; the preloaded modules are "
                          "networkx and the standard library's math, heapq, itertools, collections, "
                          "functools, json, random, re, bisect, copy, typing, dataclasses, "
                          "statistics, fractions, decimal, operator, string" % name, name=name)
    if event == "open" and args and args[0] == "<plan>":
        # A SyntaxError looks up its source line in the file "<plan>": there is none; the
        # interpreter copes with a failed open (and we report the line from our copy).
        raise OSError("the plan has no source file in the sandbox")
    if event in FORBIDDEN_EXACT or event.startswith(FORBIDDEN_PREFIXES):
        try:
            detail = repr(args[0]) if args else ""
        except Exception:  # noqa: BLE001
            detail = ""
        forbidden(event, detail)


sys.addaudithook(audit)


# 4. The plan.
def qualified_type(e):
    t = type(e)
    mod = getattr(t, "__module__", "") or ""
    return t.__qualname__ if mod in ("builtins", "__plan__", "") else mod + "." + t.__qualname__


def text_of(e):
    try:
        s = str(e)
    except Exception:  # noqa: BLE001
        s = "<str() of the exception failed>"
    return s[:4000]


def format_traceback(e):
    # Without linecache: no source file may be read any more; the plan's own lines we have.
    frames = []
    for frame, lineno in traceback.walk_tb(e.__traceback__):
        fn = frame.f_code.co_filename
        if fn == "<string>":  # this bootstrap
            continue
        frames.append((fn, lineno, frame.f_code.co_name))
    if len(frames) > 30:
        frames = frames[:10] + [("...", len(frames) - 30, "")] + frames[-20:]
    lines = ["Traceback (most recent call last):"]
    plan_line = 0
    for fn, lineno, name in frames:
        if fn == "...":
            lines.append("  [... %d more frames ...]" % lineno)
            continue
        lines.append('  File "%s", line %d, in %s' % (fn, lineno, name))
        if fn == "<plan>":
            plan_line = lineno
            if 1 <= lineno <= len(plan_source_lines):
                lines.append("    " + plan_source_lines[lineno - 1].strip()[:200])
    lines.append("%s: %s" % (qualified_type(e), text_of(e)))
    return "\n".join(lines), plan_line


def finish(code=0):
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except Exception:  # noqa: BLE001
        pass
    os._exit(code)


def report_exception(e):
    tb, line = format_traceback(e)
    emit({"t": "exception", "stage": STAGE, "type": qualified_type(e), "message": text_of(e),
          "traceback": tb[:16000], "line": line})
    finish()


def is_no_solution(e):
    names = {c.__name__ for c in type(e).__mro__}
    if names & {"NoSolution", "NoPath", "NoTour", "Infeasible", "InfeasibleError", "NoSolutionError"}:
        return True
    return isinstance(e, (networkx.NetworkXNoPath, networkx.NetworkXNoCycle, networkx.NetworkXUnfeasible))


def node_name(n):
    return n if isinstance(n, str) else str(n)


def number(x):
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        try:
            x = float(x)
        except Exception:  # noqa: BLE001
            return None
    x = float(x)
    return x if math.isfinite(x) else None


def emit_graph(g):
    if not (hasattr(g, "nodes") and hasattr(g, "edges") and hasattr(g, "is_directed")):
        emit({"t": "bad", "stage": "create_graph",
              "message": "create_graph() returned %s, not a networkx graph" % type(g).__name__})
        finish()
    edges = []
    for u, v, d in g.edges(data=True):
        w = d.get("weight", 1) if isinstance(d, dict) else 1
        x = number(w)
        if x is None or x < 0:
            emit({"t": "bad", "stage": "create_graph",
                  "message": "the edge (%s, %s) has weight %r; weights must be finite non-negative numbers"
                             % (node_name(u), node_name(v), w)})
            finish()
        edges.append([node_name(u), node_name(v), x])
    emit({"t": "graph", "directed": bool(g.is_directed()),
          "nodes": [node_name(n) for n in g.nodes], "edges": edges})


def json_safe(x, depth=0):
    if depth > 8:
        return str(x)
    if x is None or isinstance(x, (bool, str)):
        return x
    if isinstance(x, (int, float)):
        return x if math.isfinite(float(x)) else str(x)
    if isinstance(x, dict):
        return {str(k): json_safe(v, depth + 1) for k, v in list(x.items())[:10000]}
    if isinstance(x, (list, tuple)):
        return [json_safe(v, depth + 1) for v in list(x)[:100000]]
    if isinstance(x, (set, frozenset)):
        items = [json_safe(v, depth + 1) for v in list(x)[:100000]]
        try:
            return sorted(items)
        except TypeError:
            return items
    return str(x)


def emit_answer(value):
    if value is None:
        emit({"t": "infeasible", "type": "None", "message": "solve_problem returned None"})
        return
    cost = None
    path = value
    if isinstance(value, dict):
        path = value.get("path", value.get("route", value.get("tour")))
        cost = value.get("cost", value.get("length", value.get("distance")))
    elif isinstance(value, tuple) and len(value) == 2 and isinstance(value[0], (list, tuple)) \
            and number(value[1]) is not None:
        path, cost = value
    if isinstance(path, (list, tuple)):
        if len(path) == 0:
            emit({"t": "infeasible", "type": "[]", "message": "solve_problem returned an empty path"})
            return
        emit({"t": "path", "path": [node_name(n) for n in path], "cost": number(cost)})
        return
    emit({"t": "bad", "stage": "solve_problem",
          "message": "solve_problem returned %s (%s); return the path as a list of room names"
                     % (type(value).__name__, text_of(value)[:200])})


def main():
    global STAGE
    try:
        program = program_bytes.decode("utf-8")
    except UnicodeDecodeError as e:
        emit({"t": "syntax_error", "message": "the program is not UTF-8: %s" % e, "line": 0, "column": 0})
        finish()
    plan_source_lines.extend(program.splitlines())
    STAGE = "compile"
    emit({"t": "ready", "setup_ms": (time.perf_counter() - T0) * 1000.0})
    t_run = time.perf_counter()
    try:
        code = compile(program, "<plan>", "exec", dont_inherit=True)
    except (SyntaxError, ValueError) as e:
        emit({"t": "syntax_error", "type": type(e).__name__, "message": text_of(getattr(e, "msg", e)),
              "line": getattr(e, "lineno", 0) or 0, "column": getattr(e, "offset", 0) or 0,
              "text": (getattr(e, "text", "") or "")[:300]})
        finish()
    ns = {"__name__": "__plan__", "__builtins__": builtins}
    try:
        STAGE = "exec"
        emit({"t": "stage", "stage": STAGE})
        exec(code, ns)
        for name in ("create_graph", "solve_problem"):
            if not callable(ns.get(name)):
                emit({"t": "missing", "name": name})
                finish()
        STAGE = "create_graph"
        emit({"t": "stage", "stage": STAGE})
        graph = ns["create_graph"]()
        emit_graph(graph)
        if "args" not in ns:
            emit({"t": "missing", "name": "args"})
            finish()
        args = ns["args"]
        emit({"t": "args", "args": json_safe(args)})
        STAGE = "solve_problem"
        emit({"t": "stage", "stage": STAGE})
        try:
            value = ns["solve_problem"](graph, args)
        except Exception as e:  # noqa: BLE001
            if not is_no_solution(e):
                raise
            emit({"t": "infeasible", "type": qualified_type(e), "message": text_of(e)})
        else:
            emit_answer(value)
    except SystemExit as e:
        emit({"t": "exit", "stage": STAGE, "code": text_of(e.code)})
        finish()
    except BaseException as e:  # noqa: BLE001
        report_exception(e)
    emit({"t": "done", "run_ms": (time.perf_counter() - t_run) * 1000.0})
    finish()


main()
