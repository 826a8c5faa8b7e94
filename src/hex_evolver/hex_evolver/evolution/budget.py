"""What every optimizer shares: its generations counted against the run's budget, and a library
object's state carried in a JSON checkpoint (no rclpy)."""
from __future__ import annotations

import base64
import pickle


def pickled(obj) -> str:
    """A library's whole strategy object as text for the JSON checkpoint (cma's, pyribs' scheduler)."""
    return base64.b64encode(pickle.dumps(obj)).decode("ascii")


def unpickled(text: str):
    """The object `pickled` wrote; load checkpoints only from run folders you made (pickle runs code)."""
    return pickle.loads(base64.b64decode(text))


class Budget:
    """`done` once `generation` reaches `config.generations`; `_refuse_when_done` for ask()."""

    @property
    def done(self) -> bool:
        return self.generation >= self.config.generations

    def _refuse_when_done(self) -> None:
        if self.done:
            raise RuntimeError(f"the run is complete after {self.config.generations} generations")
