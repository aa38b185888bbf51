"""Long computations release the GIL and stop on Ctrl-C (SIGINT → KeyboardInterrupt)."""

import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import tirevib

LONG_CALLS = {
    # chunked: frequencies in blocks, signals checked between blocks
    "belt map": 't.belt.map(nmax=2000, fmax_hz=100000.0, df_hz=1.0)',
    # one indivisible call on a worker thread, signals checked while waiting
    "shell campbell": 's.shell.campbell(speed_range=(0, 1000, 100000), n=range(0, 201))',
}


@pytest.mark.parametrize("name", list(LONG_CALLS))
def test_ctrl_c_interrupts(name):
    code = textwrap.dedent(
        f"""
        import signal, sys, tirevib
        # Python turns SIGINT into KeyboardInterrupt only if SIGINT was not ignored when it
        # started; a shell script's background job (`cmd &`) or nohup ignores it, and the child
        # inherits that. Install the handler, so the test checks tirevib, not how it was started.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        t = tirevib.Tyre.preset("wrangler-fig13")
        s = tirevib.Tyre.preset("shell-example")
        print("started", flush=True)
        try:
            {LONG_CALLS[name]}
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(7)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        # Watchdog only (the whole computation would take hours): the interrupt must arrive.
        out, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 7, err
    assert "interrupted" in out


def test_gil_is_released_during_a_long_call():
    """Another Python thread keeps running while a belt map computes."""
    t = tirevib.Tyre.preset("wrangler-fig13")
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    try:
        t0 = time.perf_counter()
        t.belt.map(nmax=36, fmax_hz=600.0, df_hz=1.0)
        t1 = time.perf_counter()
    finally:
        done.set()
        th.join()
    during = [x for x in ticks if t0 < x < t1]
    assert len(during) >= 2, (len(during), t1 - t0)
