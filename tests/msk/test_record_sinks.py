"""Replays never hang: each case runs headless in a child process with a deadline and must end quickly with a
clear ReplayError (the record functions are called directly, not the whole CLI).

Before these fixes (rerun 0.41 sinks used directly): a file-size limit hung the process for good (SIGINT ignored)
and left a hidden ``.replay.rrd.*.part.rrd``; ``--spawn`` without a global recording streamed to 127.0.0.1:9876
and hung; ``--connect`` to a silent TCP listener took 60 s, then up to ~400 s in rerun's shutdown.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from msk.errors import MskError
from msk.record.sinks import ReplayError, ViewerError, check_spawn, check_viewer, viewer_url

ROOT = Path(__file__).resolve().parents[2]
DEADLINE_S = 30.0

SCENE = """
import numpy as np
from msk.record import record_replay
n = 40
rng = np.random.default_rng(0)
v = rng.normal(size=(3000, 3)) * 0.02
f = rng.integers(0, len(v), size=(2000, 3))
kw = dict(time=np.linspace(0.0, 1.0, n), contact_mesh=(v, f), face_pressure_pa=rng.random((n, len(f))) * 1e7)
"""


def run_child(body: str, *, env: dict | None = None, fsize: int | None = None) -> tuple[subprocess.CompletedProcess,
                                                                                          float]:
    """Run ``body`` in a fresh Python; it prints ``ERROR <type>: <message>`` and exits 3 on an MskError."""
    code = "import sys\ntry:\n" + textwrap.indent(textwrap.dedent(body), "    ") + (
        "\nexcept Exception as exc:\n"
        "    from msk.errors import MskError\n"
        "    if not isinstance(exc, MskError):\n"
        "        raise\n"
        "    print(f'ERROR {type(exc).__name__}: {exc}')\n"
        "    sys.exit(3)\n")

    def limit():
        if fsize is not None:
            import resource

            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))

    child_env = dict(os.environ if env is None else env, PYTHONPATH=str(ROOT))
    t0 = time.monotonic()
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=DEADLINE_S,
                          env=child_env, cwd=ROOT, preexec_fn=limit, start_new_session=True)
    return done, time.monotonic() - t0


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="POSIX only (RLIMIT_FSIZE, named pipes)")
def test_file_size_limit_fails_fast_and_leaves_nothing(tmp_path):
    out = tmp_path / "out"
    body = SCENE + f"record_replay({str(out / 'replay.rrd')!r}, **kw)\nprint('WROTE')\n"
    done, seconds = run_child(body, fsize=200_000)
    assert done.returncode == 3, done.stdout + done.stderr
    assert "ERROR ReplayWriteError: cannot write the replay" in done.stdout
    assert "File too large" in done.stdout and "replay.rrd" in done.stdout
    assert seconds < 20.0
    assert list(out.iterdir()) == []  # neither replay.rrd nor a hidden .replay.rrd.*.part.rrd


def test_the_same_replay_is_written_without_the_limit(tmp_path):
    """The control of the case above (in this process): only the limit made it fail, the file is > 200 kB."""
    from msk.record import record_replay

    scope: dict = {}
    exec(SCENE, scope)  # noqa: S102 (the test's own scene code)
    path = tmp_path / "replay.rrd"
    assert record_replay(path, **scope["kw"]) == path
    assert path.stat().st_size > 200_000
    assert [p.name for p in tmp_path.iterdir()] == ["replay.rrd"]


def test_unreachable_address_fails_fast():
    """Pure socket code with timeouts (no rerun stream is made), so checked in this process. 10.255.255.1 either
    times out, is unreachable, or (behind a transparent proxy) answers without being a gRPC server."""
    t0 = time.monotonic()
    with pytest.raises(ViewerError, match=r"--connect: .*10\.255\.255\.1:9") as info:
        check_viewer("10.255.255.1:9", timeout_s=2.0)
    assert "is not a rerun viewer" in str(info.value) or "no rerun viewer is listening" in str(info.value)
    assert time.monotonic() - t0 < 7.0


@pytest.fixture
def silent_listener():
    """A plain TCP server that accepts connections and never says anything."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    held = []

    def accept():
        while True:
            try:
                held.append(server.accept()[0])
            except OSError:
                return

    threading.Thread(target=accept, daemon=True).start()
    yield server.getsockname()[1]
    server.close()
    for conn in held:
        conn.close()


def test_non_rerun_listener_is_refused_fast(silent_listener):
    body = (SCENE + f"record_replay(None, connect='127.0.0.1:{silent_listener}', **kw)\n")
    done, seconds = run_child(body)
    assert done.returncode == 3, done.stdout + done.stderr
    assert f"ERROR ViewerError: --connect: something listens at 127.0.0.1:{silent_listener}, but it is not a " \
           "rerun viewer (no answer to a gRPC call within 3 s)" in done.stdout
    assert seconds < 15.0


def test_http1_listener_is_refused():
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()

    def answer():
        conn, _ = server.accept()
        conn.recv(1000)
        conn.sendall(b"HTTP/1.1 400 Bad Request\r\ncontent-length: 0\r\n\r\n")
        conn.close()

    threading.Thread(target=answer, daemon=True).start()
    with pytest.raises(ViewerError, match="not a rerun viewer"):
        check_viewer(f"127.0.0.1:{server.getsockname()[1]}", timeout_s=2.0)
    server.close()


def test_spawn_without_display_is_refused_at_once(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    path = tmp_path / "replay.rrd"
    done, seconds = run_child(SCENE + f"record_replay({str(path)!r}, spawn=True, **kw)\n", env=env)
    assert done.returncode == 3, done.stdout + done.stderr
    if sys.platform not in ("darwin", "win32"):
        assert "neither DISPLAY nor WAYLAND_DISPLAY is set" in done.stdout, done.stdout
    assert "Rerun is disabled" not in done.stderr
    assert seconds < 15.0
    assert not path.exists()  # refused before anything was written


@pytest.mark.skipif(sys.platform in ("darwin", "win32"), reason="X11/Wayland display check")
def test_check_spawn_needs_a_display():
    with pytest.raises(ViewerError, match="no display"):
        check_spawn(env={})
    if shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun"):
        assert Path(check_spawn(env={"DISPLAY": ":0"})).name.startswith("rerun")


@pytest.mark.parametrize(("address", "url"), [
    ("127.0.0.1:9876", "rerun+http://127.0.0.1:9876/proxy"),
    ("localhost", "rerun+http://localhost:9876/proxy"),
    ("http://viewer.example", "rerun+http://viewer.example:9876/proxy"),
    ("http://viewer.example:9000/", "rerun+http://viewer.example:9000/proxy"),
    ("rerun+http://10.0.0.2:9877/proxy", "rerun+http://10.0.0.2:9877/proxy"),
    ("rerun+https://host:443/proxy", "rerun+https://host:443/proxy"),
    ("[::1]:9000", "rerun+http://[::1]:9000/proxy"),
    (" host:1234 ", "rerun+http://host:1234/proxy"),
])
def test_viewer_url_forms(address, url):
    assert viewer_url(address) == url


@pytest.mark.parametrize(("address", "message"), [
    ("", "empty address"),
    ("host:port", "port"),
    ("host:70000", "port"),
    ("host:0", "port 0"),
    ("ftp://host:21", "unsupported scheme 'ftp'"),
    (":9876", "no host name"),
])
def test_viewer_url_errors_are_msk_errors(address, message):
    with pytest.raises(ViewerError, match=message) as info:
        viewer_url(address)
    assert isinstance(info.value, ReplayError) and isinstance(info.value, MskError)


@pytest.fixture
def grpc_server():
    """A real rerun gRPC server (``rerun --serve-grpc``, no viewer window)."""
    exe = shutil.which("rerun", path=str(Path(sys.executable).parent)) or shutil.which("rerun")
    if exe is None:
        pytest.skip("rerun executable not installed")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen([exe, "--serve-grpc", "--port", str(port)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        for _ in range(100):
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.1)
        yield port
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)


def test_real_rerun_server_is_accepted_and_streamed_to(grpc_server, tmp_path):
    assert check_viewer(f"localhost:{grpc_server}") == f"rerun+http://localhost:{grpc_server}/proxy"
    path = tmp_path / "replay.rrd"
    done, seconds = run_child(SCENE + f"print(record_replay({str(path)!r}, connect='http://127.0.0.1:{grpc_server}',"
                                      " **kw))\n")
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.strip() == str(path) and path.is_file()
    assert seconds < 20.0


def test_contact_colours_in_chunks_equal_one_chunk(tmp_path, monkeypatch):
    """Frames sent in many small chunks read back exactly as one chunk of all frames."""
    from msk.record import record_replay, rerun_parts
    from msk.record.readback import read_replay

    rng = np.random.default_rng(1)
    n, v = 7, rng.normal(size=(12, 3)) * 0.02
    f = rng.integers(0, 12, size=(9, 3))
    kw = dict(time=np.linspace(0.0, 1.0, n), contact_mesh=(v, f), face_pressure_pa=rng.random((n, 9)) * 1e7)
    colours = {}
    for name, chunk_bytes in (("one", 1 << 30), ("many", 1)):  # 1 byte: one frame per chunk
        monkeypatch.setattr(rerun_parts, "CONTACT_CHUNK_BYTES", chunk_bytes)
        for coloring in ("face", "vertex"):
            path = record_replay(tmp_path / f"{name}_{coloring}.rrd", pressure_coloring=coloring, **kw)
            frames = read_replay(path)["/world/contact/surface"].frames
            assert frames["frame"] == list(range(n))
            colours[name, coloring] = frames["Mesh3D:vertex_colors"]
    for coloring in ("face", "vertex"):
        assert colours["one", coloring] == colours["many", coloring]
        assert len(set(map(tuple, colours["one", coloring]))) == n  # random pressures: every frame differs


def test_closed_port_is_refused_at_once():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # closed again when the block ends: nothing listens there
    t0 = time.monotonic()
    with pytest.raises(ViewerError, match=f"no rerun viewer is listening at 127.0.0.1:{port}"):
        check_viewer(f"127.0.0.1:{port}", timeout_s=2.0)
    assert time.monotonic() - t0 < 2.0
