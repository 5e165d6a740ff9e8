# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""Reading OpenFOAM dictionaries through foamDictionary (so #include,
$variables and the OpenFOAM syntax work as in the solvers), with errors in
the spirit of OpenFOAM's FatalIOError: the file, the entry, what was
expected. Every entry read is recorded, so that the caller can refuse the
entries it never read (misspellings)."""
import subprocess
import sys


class InputError(Exception):
    """A bad input: file, entry (or None) and what is wrong."""

    def __init__(self, file, entry, message):
        super().__init__(message)
        self.file, self.entry, self.message = file, entry, message

    def report(self, prog):
        where = "file: %s" % self.file
        if self.entry:
            where += ", entry: %s" % self.entry
        return "\n--> %s: FATAL IO ERROR:\n    %s\n    %s\n" % (
            prog, where, self.message.replace("\n", "\n    "))


def warn(prog, message):
    print("--> %s: WARNING:\n    %s" % (prog, message.replace("\n", "\n    ")),
          file=sys.stderr)


def _foamDictionary(path, args):
    r = subprocess.run(["foamDictionary", "-disableFunctionEntries"] + args + [path],
                       capture_output=True, text=True)
    return r.returncode, r.stdout.strip(), r.stderr.strip()


class Dictionary:
    """One dictionary file; entries are addressed as "a/b" (sub-dictionary
    a, entry b)."""

    def __init__(self, path):
        self.path = path
        self.read = set()
        rc, out, err = _foamDictionary(path, ["-keywords"])
        if rc != 0:
            raise InputError(path, None, "cannot read the dictionary:\n" + err[-600:])
        self.top = [k for k in out.split() if k != "FoamFile"]

    def keywords(self, sub=None):
        if sub is None:
            return list(self.top)
        rc, out, _ = _foamDictionary(self.path, ["-entry", sub, "-keywords"])
        return out.split() if rc == 0 else []

    def has(self, entry):
        head, _, rest = entry.partition("/")
        if head not in self.top:
            return False
        return not rest or rest in self.keywords(head)

    def value(self, entry, default=None, required=False):
        """The raw text of an entry, or default if it is absent."""
        self.read.add(entry)
        if not self.has(entry):
            if required:
                raise InputError(self.path, entry, "missing entry '%s' (required)" % entry)
            return default
        rc, out, err = _foamDictionary(self.path, ["-entry", entry, "-value"])
        if rc != 0:
            raise InputError(self.path, entry, "cannot read entry '%s':\n%s" % (entry, err[-400:]))
        return out

    def word(self, entry, valid=None, default=None, required=False):
        v = self.value(entry, default, required)
        if v is not None and valid is not None and v not in valid:
            raise InputError(self.path, entry, "entry '%s' is '%s', expected one of: %s"
                             % (entry, v, " ".join(valid)))
        return v

    def number(self, entry, default=None, required=False, low=None, what="a number"):
        v = self.value(entry, default, required)
        if v is None:
            return None
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise InputError(self.path, entry, "entry '%s' is '%s', expected %s" % (entry, v, what))
        if low is not None and not x > low:
            raise InputError(self.path, entry, "entry '%s' = %s, expected %s > %g"
                             % (entry, v, what, low))
        return x

    def vector(self, entry, required=False):
        v = self.value(entry, None, required)
        if v is None:
            return None
        try:
            x = [float(s) for s in v.strip().strip("()").split()]
        except ValueError:
            x = []
        if len(x) != 3:
            raise InputError(self.path, entry, "entry '%s' is '%s', expected a vector (x y z)"
                             % (entry, v))
        return x

    def refuseUnread(self, allowed=()):
        """Fails on entries (top level and one level down) never read."""
        known = set(self.read) | set(allowed)
        tops = {e.split("/")[0] for e in known}
        for k in self.top:
            if k not in tops:
                raise InputError(self.path, k, "unknown entry '%s'; valid entries: %s"
                                 % (k, " ".join(sorted(tops))))
            for s in self.keywords(k):
                if "%s/%s" % (k, s) not in known:
                    valid = sorted(e.split("/")[1] for e in known if e.startswith(k + "/"))
                    raise InputError(self.path, "%s/%s" % (k, s),
                                     "unknown entry '%s' in '%s'; valid entries: %s"
                                     % (s, k, " ".join(valid)))
