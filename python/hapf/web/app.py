"""The Starlette application of ``hapf serve``: the static page and the JSON API.

Why Starlette: the API's validation is hapf's own (the declared parameters and the
planners' checks, which already name every problem), so FastAPI's pydantic models would
only restate it; Starlette is the toolkit FastAPI is built on, small and well kept, with
a test client. uvicorn serves it. The handlers in :mod:`hapf.web.api` run on the server's
thread pool, so concurrent requests are served while the core holds no GIL.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from hapf.web import api

STATIC = Path(__file__).resolve().parent / "static"


async def _body(request: Request) -> Any:
    """The request's JSON body, refused (413) beyond api.MAX_BODY_BYTES before it is all read."""
    declared = request.headers.get("content-length")
    if declared is not None:
        if not declared.isdigit():
            raise api.ApiError(400, "Content-Length must be a number of bytes")
        if int(declared) > api.MAX_BODY_BYTES:
            raise api.ApiError(413, f"the body has {declared} bytes, more than the limit of "
                                    f"{api.MAX_BODY_BYTES}")
    chunks = []
    size = 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > api.MAX_BODY_BYTES:
            raise api.ApiError(413, f"the body exceeds the limit of {api.MAX_BODY_BYTES} bytes")
        chunks.append(chunk)
    raw = b"".join(chunks)
    if not raw:
        raise api.ApiError(400, "the request needs a JSON body")
    try:
        return json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise api.ApiError(400, f"the body is not valid JSON: {error}") from None


def _json(data: Any) -> JSONResponse:
    return JSONResponse(data, headers={"Cache-Control": "no-store"})


async def index(request: Request) -> Response:
    return FileResponse(STATIC / "index.html")


async def maps(request: Request) -> Response:
    return _json(await run_in_threadpool(api.maps))


async def map_detail(request: Request) -> Response:
    return _json(await run_in_threadpool(api.map_detail, request.path_params["name"]))


async def upload(request: Request) -> Response:
    return _json(await run_in_threadpool(api.upload, await _body(request)))


async def plan(request: Request) -> Response:
    return _json(await run_in_threadpool(api.plan, await _body(request)))


async def fields(request: Request) -> Response:
    png, headers = await run_in_threadpool(api.fields, await _body(request))
    return Response(png, media_type="image/png",
                    headers={**headers, "Cache-Control": "no-store",
                             "Access-Control-Expose-Headers": ", ".join(headers)})


async def simulate(request: Request) -> Response:
    return _json(await run_in_threadpool(api.simulate, await _body(request)))


async def api_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, api.ApiError)
    return JSONResponse({"error": exc.message}, status_code=exc.status)


async def http_error(request: Request, exc: Exception) -> Response:
    assert isinstance(exc, HTTPException)
    return JSONResponse({"error": exc.detail}, status_code=exc.status_code)


def create_app() -> Starlette:
    """The application: ``/`` (the page), ``/static`` and the ``/api`` routes."""
    routes = [
        Route("/", index),
        Route("/api/maps", maps, methods=["GET"]),
        Route("/api/maps/{name:str}", map_detail, methods=["GET"]),
        Route("/api/upload", upload, methods=["POST"]),
        Route("/api/plan", plan, methods=["POST"]),
        Route("/api/fields", fields, methods=["POST"]),
        Route("/api/simulate", simulate, methods=["POST"]),
        Mount("/static", StaticFiles(directory=STATIC), name="static"),
    ]
    return Starlette(routes=routes, exception_handlers={api.ApiError: api_error,
                                                        HTTPException: http_error})
