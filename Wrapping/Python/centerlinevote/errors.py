# SPDX-License-Identifier: BSD-3-Clause
"""VTK's error and warning messages, collected instead of printed."""


class ErrorLog:
    """Collects the error and warning messages of VTK algorithms instead of printing them."""

    def __init__(self, *algorithms):
        self.messages = []
        self.warnings = []
        for algorithm in algorithms:
            algorithm.AddObserver("ErrorEvent", self._on_error)
            algorithm.AddObserver("WarningEvent", self._on_warning)
            # The executive then says the algorithm "returned failure": nothing to add.
            algorithm.GetExecutive().AddObserver("ErrorEvent", lambda *unused: None)

    @staticmethod
    def _text(message):
        text = str(message or "unknown error")
        # VTK's text is "ERROR: In file, line N\nvtkClass (address): what": keep "what".
        if "): " in text:
            text = text.split("): ", 1)[1]
        return " ".join(text.split())

    def _on_error(self, caller, event, message=None):
        self.messages.append(self._text(message))

    def _on_warning(self, caller, event, message=None):
        self.warnings.append(self._text(message))

    # VTK passes the message to observers that declare a string call data.
    _on_error.CallDataType = 13  # vtkmodules.util.vtkConstants.VTK_STRING
    _on_warning.CallDataType = 13
