"""The local web app (``vesselcgal serve``) and the self-contained result page (``vesselcgal report --html``).

``app`` (FastAPI: the page and its JSON API), ``runs`` (each run in its own folder and process,
one at a time), ``uploads`` (meshes recognised by content), ``preview`` (an upload as coloured GLB),
``standalone`` (one HTML file per report). The page's scripts are in ``static/``: ``vessel_ui.js``
is three.js and the result page bundled from ``web/viewer/`` (``npm run build`` there).
"""
