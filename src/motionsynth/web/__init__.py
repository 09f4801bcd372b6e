"""The local web editor (``motionsynth serve``): a FastAPI app and its bundled single page."""

from motionsynth.web.app import Limits, create_app

__all__ = ["Limits", "create_app"]
