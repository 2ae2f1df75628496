"""core.files: the one sha256 of a file every layer checks archives and manifests with."""

from __future__ import annotations

import hashlib

from smartx.core.files import file_sha256


def test_file_sha256_is_the_digest_of_the_whole_file_across_read_blocks(tmp_path):
    data = bytes(range(256)) * 5000 + b"tail"  # over one 1 MiB read block, not a multiple of it
    path = tmp_path / "blob.bin"
    path.write_bytes(data)
    assert file_sha256(path) == hashlib.sha256(data).hexdigest()
    assert file_sha256(str(path)) == file_sha256(path)  # a str path works as well
    (tmp_path / "empty").write_bytes(b"")
    assert file_sha256(tmp_path / "empty") == hashlib.sha256(b"").hexdigest()
