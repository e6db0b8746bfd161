"""roadsight's exceptions. The native module raises these classes."""

from typing import Any, Dict, Optional


class Error(Exception):
    """A failure that is not the caller's input: a file that cannot be written, a full disk."""


class BadInput(Error, ValueError):
    """Bad input: a malformed file, an unknown or mistyped key, a wrong array shape, an
    impossible goal. The message names the file, line or field and says what to do (the
    command line's exit code 2)."""


class Interrupted(KeyboardInterrupt):
    """A run stopped by Ctrl-C (or a ``progress`` callback that returned ``False``) after its
    generation or epoch in progress, with its checkpoint written.

    ``so_far`` holds the best answer so far (method, sensors, value), ``checkpoint`` the
    checkpoint file and ``resume`` the call that continues the run (``resume=True``)."""

    def __init__(
        self,
        message: str,
        so_far: Optional[Dict[str, Any]] = None,
        checkpoint: Optional[str] = None,
        resume: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.so_far = so_far
        self.checkpoint = checkpoint
        self.resume = resume


# Shown as roadsight.Error etc. in tracebacks.
for _cls in (Error, BadInput, Interrupted):
    _cls.__module__ = "roadsight"
