"""Shared start of the ctest scripts of the scenario transforms (tools/rotate_scenario.py,
tools/scale_walker_speed.py): arguments SOURCE_DIR CLI WORK_DIR, the skip (exit 77) without PyYAML, a clean
work directory, and run() / check()."""
import os
import shutil
import subprocess
import sys


def start(test, tool_name):
    """-> (yaml module, source dir, CLI, work dir, run(*args), check(cond, msg)) for tools/<tool_name>."""
    try:
        import yaml
    except ImportError:
        print(f"{test}: skipped, PyYAML is not installed (tools/dev deps installs python3-yaml)")
        sys.exit(77)
    src, cli, work = sys.argv[1:4]
    tool = os.path.join(src, "tools", tool_name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    def run(*args):
        return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)

    def check(cond, msg):
        if not cond:
            print("FAIL:", msg)
            sys.exit(1)

    return yaml, src, cli, work, run, check
