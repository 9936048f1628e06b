"""What tools/rotate_scenario.py and tools/scale_walker_speed.py share: reading a scenario YAML, refusing bad
input (exit 2, `<tool>: <what>` on stderr) and writing the transformed copy through a temporary file in the
output's directory, renamed into place (removed again if the write fails). Needs PyYAML (python3-yaml).
"""
import os
import sys
import tempfile

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs PyYAML (Debian: apt-get install python3-yaml)")


def fail(tool, msg):
    print(f"{tool}: {msg}", file=sys.stderr)
    sys.exit(2)


def load(tool, path):
    """The scenario mapping in `path`; exit 2 naming the file when it cannot be read or is not a mapping."""
    try:
        with open(path) as f:
            d = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(tool, f"{path}: {e}")
    if not isinstance(d, dict):
        fail(tool, f"{path}: not a scenario mapping")
    return d


def write(tool, d, out, header):
    """Writes `# header` and the mapping `d` to `out` via a temporary file and a rename."""
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(out)), prefix=f".{tool}_", suffix=".yaml")
        with os.fdopen(fd, "w") as f:
            f.write(f"# {header}\n")
            yaml.safe_dump(d, f, default_flow_style=None, sort_keys=False)
        os.replace(tmp, out)
    except OSError as e:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
        fail(tool, f"--out {out}: {e}")
