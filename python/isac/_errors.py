"""The exceptions of the isac package. Every one is a ValueError whose
message is the one line the command line prints after ``isac: error:``."""


class InputError(ValueError):
    """Bad input to the engine: flags, an output that exists, ... (exit code 2
    on the command line)."""


class JobFileError(InputError):
    """A job file (or job dict) the engine refuses: one problem per line,
    ``FILE:LINE: key: message``."""


class ResultsFileError(InputError):
    """A results file that cannot be used as asked: missing, not an isac
    results file, damaged, made from another job file, or in use."""


class EvalInputError(InputError):
    """An ``isac eval`` input the engine refuses: ``WHERE: key: message``."""


class SdpaError(InputError):
    """An SDPA problem that cannot be read: ``FILE:LINE: message``."""
