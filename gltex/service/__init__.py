"""The HTTP render service behind ``gltex serve``.

An HTTP process (``api``, FastAPI) validates requests and writes jobs into a SQLite store
(``store``) under the data folder; worker processes (``worker``), each owning one GL
context, claim jobs atomically under a lease with heartbeats, run them (``jobs``) into a
staging folder and rename the result into place before marking the job completed.
"""
