"""The options of the test tools' run commands (fmpy_tool.py, cosim_tool.py), declared once.

`parser(prog)` has --stop S and --step H (seconds) and --record a,b,c; a command adds what else it
takes: --start NAME=VALUE (`name_value`, repeatable), --change T:NAME=VALUE (`timed_change`,
repeatable), flags. An unknown option or a malformed value stops the tool with argparse's message
(exit status 2), naming the option.
"""
import argparse


def name_value(text):
    """'name=value' -> (name, value text)."""
    name, sep, value = text.partition('=')
    if not sep or not name:
        raise argparse.ArgumentTypeError(f'expected NAME=VALUE, got {text!r}')
    return name, value


def timed_change(text):
    """'t:name=value' -> (t [s], (name, value text))."""
    t, sep, nv = text.partition(':')
    if not sep:
        raise argparse.ArgumentTypeError(f'expected T:NAME=VALUE, got {text!r}')
    try:
        return float(t), name_value(nv)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected a time in seconds before the colon, got {t!r}') from None


def names(text):
    """'a,b,c' -> ['a', 'b', 'c']."""
    return text.split(',')


def parser(prog, stop=None, step=None, record=None):
    """--stop, --step and --record with these defaults."""
    p = argparse.ArgumentParser(prog=prog)
    p.add_argument('--stop', type=float, default=stop, help='stop time [s]')
    p.add_argument('--step', type=float, default=step, help='communication step [s]')
    p.add_argument('--record', type=names, default=record, help='variables to record, comma-separated')
    return p


def with_starts_and_changes(p):
    """Adds the repeatable --start NAME=VALUE and --change T:NAME=VALUE."""
    p.add_argument('--start', type=name_value, action='append', default=[], help='a start value')
    p.add_argument('--change', type=timed_change, action='append', default=[], help='a value set at time T')
    return p
