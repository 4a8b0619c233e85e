"""The one error type of the generator: FILE:LINE: FIELD: message."""


class ModelError(Exception):
    def __init__(self, path, line, field, message):
        self.path = path
        self.line = line
        self.field = field
        self.message = message
        where = f"{path}:{line}" if line else f"{path}"
        # A field path holds the file's keys verbatim: show a line break in one as \n, so the
        # message stays one line.
        shown = "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(field))
        super().__init__(f"{where}: {shown}: {message}")
