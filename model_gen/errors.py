"""The one error type of the generator: FILE:LINE: FIELD: message."""


class ModelError(Exception):
    def __init__(self, path, line, field, message):
        self.path = path
        self.line = line
        self.field = field
        self.message = message
        where = f"{path}:{line}" if line else f"{path}"
        super().__init__(f"{where}: {field}: {message}")
