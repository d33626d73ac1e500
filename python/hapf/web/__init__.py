"""hapf's playground in the browser: ``hapf serve`` (needs ``pip install 'hapf[web]'``).

:func:`create_app` builds the Starlette application (the page and the JSON API of
:mod:`hapf.web.api`); :func:`serve` runs it with uvicorn.
"""

from __future__ import annotations

import ipaddress
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from starlette.applications import Starlette

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


def is_local(host: str) -> bool:
    """True for a loopback host name or address."""
    if host in LOCAL_HOSTS:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def create_app() -> Starlette:
    """The Starlette application (imported lazily: the web extra is optional)."""
    from hapf.web.app import create_app as make

    return make()


def serve(host: str = "127.0.0.1", port: int = 8765, *, open_browser: bool = False,
          allow_remote: bool = False) -> None:
    """Serve the playground until interrupted; a non-loopback host needs ``allow_remote``."""
    if not is_local(host):
        if not allow_remote:
            raise ValueError(f"--host {host} is not a loopback address: anyone who can reach it "
                             "could use the server; pass --allow-remote to serve it anyway")
        print(f"hapf serve: warning: serving on {host}, reachable from other machines; the "
              "API has no authentication", file=sys.stderr)
    import uvicorn

    url = f"http://{'[' + host + ']' if ':' in host else host}:{port}/"
    print(f"hapf serve: {url} (Ctrl-C stops)", file=sys.stderr, flush=True)
    if open_browser:
        import threading
        import webbrowser

        threading.Timer(1.0, webbrowser.open, args=(url,)).start()
    uvicorn.run(create_app(), host=host, port=port, log_level="warning")


__all__ = ["create_app", "is_local", "serve"]
