"""``smartx assets fetch`` against archives built from ../shared/ycb and served on a
loopback HTTP server (127.0.0.1 only; nothing else is reached)."""

from __future__ import annotations

import hashlib
import http.server
import io
import socket
import sys
import tarfile
import threading
import urllib.parse
from pathlib import Path

import pytest

from smartx.catalogue.classes import Catalogue, class_by_name, classes
from smartx.catalogue.fetch import DEFAULT_BASE_URL, STAGING, archive_name, expected_files

pytestmark = pytest.mark.slow


def _cli(args, capsys) -> tuple[int, str, str]:
    from smartx.cli.main import main

    old = sys.argv
    code = 0
    try:
        sys.argv = ["smartx", *map(str, args)]
        main()
    except SystemExit as e:
        code = e.code or 0
    finally:
        sys.argv = old
    out = capsys.readouterr()
    return code, out.out, out.err


def _tgz(folder: str, files: dict[str, bytes]) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz", compresslevel=1) as tf:
        for name, data in files.items():
            info = tarfile.TarInfo(f"{folder}/google_16k/{name}" if "/" not in name else name)
            info.size = len(data)
            tf.addfile(info, io.BytesIO(data))
    return buf.getvalue()


@pytest.fixture(scope="module")
def archives(tmp_path_factory) -> dict[str, bytes]:
    """<id>_<name>_google_16k.tgz for the 27 classes, from ../shared/ycb, as the YCB server lays them out."""
    from conftest import ycb_root

    root = ycb_root()
    if root is None:
        pytest.skip("no YCB root (../shared/ycb or SMARTX_YCB_ROOT) to build archives from")
    out = {}
    for c in classes():
        src = root / c.folder / "google_16k"
        out[archive_name(c.folder)] = _tgz(
            c.folder, {p.name: p.read_bytes() for p in sorted(src.iterdir()) if p.is_file()}
        )
    return out


class Server:
    """Serves ``files`` under /google/, with Range requests unless ``ranges`` is False; a
    name in ``cut`` is sent only that many bytes, once, and the connection dropped."""

    def __init__(self, files: dict[str, bytes], ranges: bool = True) -> None:
        self.files, self.ranges, self.cut, self.requests = dict(files), ranges, {}, []
        server = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def log_message(self, *args):  # quiet
                pass

            def do_GET(self):
                name = urllib.parse.unquote(self.path.rsplit("/", 1)[-1])
                rng = self.headers.get("Range")
                server.requests.append((name, rng))
                data = server.files.get(name) if self.path.startswith("/google/") else None
                if data is None:
                    self.send_error(404, "Not Found")
                    return
                start = 0
                if rng and server.ranges:
                    start = int(rng.removeprefix("bytes=").split("-")[0])
                    if start >= len(data):
                        self.send_error(416, "Range Not Satisfiable")
                        return
                    self.send_response(206)
                    self.send_header("Content-Range", f"bytes {start}-{len(data) - 1}/{len(data)}")
                else:
                    self.send_response(200)
                self.send_header("Content-Length", str(len(data) - start))
                self.end_headers()
                if name in server.cut:
                    self.wfile.write(data[start : start + server.cut.pop(name)])
                    self.wfile.flush()
                    self.connection.shutdown(socket.SHUT_RDWR)  # drop the connection mid-file
                    self.close_connection = True
                    return
                self.wfile.write(data[start:])

        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    @property
    def url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}/google/"

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture
def server(archives):
    s = Server(archives)
    yield s
    s.close()


def _verified(root: Path, names: list[str]) -> None:
    rows = {name: (status, detail) for name, status, detail in Catalogue("ycb", root).check()}
    for n in names:
        assert rows[n][0] == "ok", (n, rows[n])


def test_the_server_listens_on_loopback_only(server):
    assert server.httpd.server_address[0] == "127.0.0.1"
    assert DEFAULT_BASE_URL == "http://ycb-benchmarks.s3-website-us-east-1.amazonaws.com/data/google/"


def test_fetch_all_27_gives_the_tree_assets_check_expects_and_a_rerun_fetches_nothing(
    server, tmp_path, capsys
):
    root = tmp_path / "ycb"
    code, out, err = _cli(["assets", "fetch", "--root", root, "--base-url", server.url], capsys)
    assert code == 0, err
    assert "27 fetched, 0 already present, 0 failed" in out
    _verified(root, [c.name for c in classes()])
    assert not (root / STAGING).exists()  # no .part, archive or staging folder left behind
    assert sorted(p.name for p in root.iterdir()) == sorted(c.folder for c in classes())
    code, out, err = _cli(["assets", "check", "--ycb-root", root], capsys)
    assert code == 0 and out.count(" ok ") == 27, out + err
    asked = len(server.requests)
    code, out, _ = _cli(["assets", "fetch", "--root", root, "--base-url", server.url], capsys)
    assert code == 0 and "0 fetched, 27 already present" in out
    assert len(server.requests) == asked  # resumable: verified classes are not downloaded again


def test_a_cut_download_resumes_with_a_range_request(server, tmp_path, capsys):
    root = tmp_path / "ycb"
    banana = archive_name("011_banana")
    server.cut[banana] = 5000
    args = ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "banana,mug"]
    code, out, err = _cli(args, capsys)
    assert (
        code == 2
        and err.startswith("error: 1 of 2 classes not fetched")
        and "cut off after 5000" in err
        and len(err.strip().splitlines()) == 1
    )
    assert not (root / "011_banana").exists()  # nothing half-installed
    assert (root / STAGING / f"{banana}.part").stat().st_size == 5000
    _verified(root, ["mug"])
    code, out, err = _cli(args, capsys)
    assert code == 0, err
    assert (banana, "bytes=5000-") in server.requests
    assert "1 fetched, 1 already present" in out
    _verified(root, ["banana", "mug"])


def test_a_server_without_ranges_sends_it_all_again(archives, tmp_path, capsys):
    s = Server(archives, ranges=False)
    try:
        root = tmp_path / "ycb"
        s.cut[archive_name("025_mug")] = 3000
        args = ["assets", "fetch", "--root", root, "--base-url", s.url, "--classes", "mug"]
        assert _cli(args, capsys)[0] == 2
        code, _, err = _cli(args, capsys)
        assert code == 0, err
        assert s.requests[-1] == (archive_name("025_mug"), "bytes=3000-")  # asked; got a 200 and started over
        _verified(root, ["mug"])
    finally:
        s.close()


def test_an_archive_with_a_changed_file_is_not_installed(server, tmp_path, capsys):
    from conftest import ycb_root

    src = ycb_root() / "011_banana" / "google_16k"
    files = {p.name: p.read_bytes() for p in src.iterdir() if p.is_file()}
    files["textured.obj"] = files["textured.obj"].replace(b"v ", b"v\t", 1)  # same size, other bytes
    server.files[archive_name("011_banana")] = _tgz("011_banana", files)
    root = tmp_path / "ycb"
    code, _, err = _cli(
        ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "banana"], capsys
    )
    assert code == 2 and "011_banana/google_16k/textured.obj is not the published file" in err
    assert not (root / "011_banana").exists()
    assert (
        not any((root / STAGING).glob("*")) if (root / STAGING).exists() else True
    )  # the bad archive is gone: fetched afresh next time


def test_only_the_listed_files_are_installed_and_an_extra_one_is_never_written(server, tmp_path, capsys):
    from conftest import ycb_root

    src = ycb_root() / "025_mug" / "google_16k"
    files = {p.name: p.read_bytes() for p in src.iterdir() if p.is_file()}
    files["extra.bin"] = bytes(8 << 20)  # not in the manifest: a stand-in for a 1 GiB payload
    files["025_mug/run_me.sh"] = b"#!/bin/sh\n"
    server.files[archive_name("025_mug")] = _tgz("025_mug", files)
    root = tmp_path / "ycb"
    code, _, err = _cli(
        ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "mug"], capsys
    )
    assert code == 0, err
    _verified(root, ["mug"])
    installed = sorted(p.name for p in (root / "025_mug").rglob("*") if p.is_file())
    assert installed == sorted(Path(rel).name for rel in expected_files("025_mug"))
    assert not list(tmp_path.rglob("extra.bin")) and not list(tmp_path.rglob("run_me.sh"))


def test_a_listed_member_larger_than_the_manifest_says_is_cut_off_and_nothing_installed(
    server, tmp_path, capsys
):
    from conftest import ycb_root

    src = ycb_root() / "025_mug" / "google_16k"
    files = {p.name: p.read_bytes() for p in src.iterdir() if p.is_file()}
    files["textured.obj"] += b"#" * (64 << 20)  # the listed name, 64 MiB too many
    server.files[archive_name("025_mug")] = _tgz("025_mug", files)
    root = tmp_path / "ycb"
    code, _, err = _cli(
        ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "mug"], capsys
    )
    assert code == 2 and "025_mug/google_16k/textured.obj' is larger than the" in err, err
    assert len(err.strip().splitlines()) == 1
    assert not (root / "025_mug").exists()
    assert (
        sum(p.stat().st_size for p in tmp_path.rglob("*") if p.is_file()) < 20 << 20
    )  # nothing unpacked stays


def test_an_archive_reaching_outside_is_refused(server, tmp_path, capsys):
    server.files[archive_name("025_mug")] = _tgz("025_mug", {"../../../escaped.txt": b"x"})
    root = tmp_path / "ycb"
    code, _, err = _cli(
        ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "mug"], capsys
    )
    assert code == 2 and "leaves its folder" in err
    assert not list(tmp_path.rglob("escaped.txt"))
    assert not (root / "025_mug").exists()


def test_archive_checksums_from_a_sha256_file(server, archives, tmp_path, capsys):
    root = tmp_path / "ycb"
    mug, banana = archive_name("025_mug"), archive_name("011_banana")
    sums = tmp_path / "SHA256SUMS"
    sums.write_text(f"{hashlib.sha256(archives[mug]).hexdigest()}  {mug}\n{'0' * 64}  {banana}\n")
    code, out, err = _cli(
        [
            "assets",
            "fetch",
            "--root",
            root,
            "--base-url",
            server.url,
            "--classes",
            "mug,banana",
            "--sha256-file",
            sums,
        ],
        capsys,
    )
    assert code == 2 and f"archive {root / STAGING / banana} has sha256" in err and "not extracting" in err
    _verified(root, ["mug"])
    assert not (root / "011_banana").exists()
    code, _, err = _cli(
        [
            "assets",
            "fetch",
            "--root",
            root,
            "--base-url",
            server.url,
            "--classes",
            "pear",
            "--sha256-file",
            sums,
        ],
        capsys,
    )
    assert code == 2 and "not listed in --sha256-file" in err


def test_a_damaged_installed_class_is_fetched_again(server, tmp_path, capsys):
    root = tmp_path / "ycb"
    args = ["assets", "fetch", "--root", root, "--base-url", server.url, "--classes", "mug,pear"]
    assert _cli(args, capsys)[0] == 0
    obj = root / "016_pear" / "google_16k" / "textured.obj"
    obj.write_bytes(obj.read_bytes()[:-10])
    server.requests.clear()
    code, out, err = _cli(args, capsys)
    assert code == 0, err
    assert [r[0] for r in server.requests] == [
        archive_name("016_pear")
    ] and "1 fetched, 1 already present" in out
    _verified(root, ["mug", "pear"])


def test_a_missing_archive_is_a_one_line_error_naming_the_address(server, tmp_path, capsys):
    del server.files[archive_name("054_softball")]
    code, _, err = _cli(
        ["assets", "fetch", "--root", tmp_path / "ycb", "--base-url", server.url, "--classes", "softball"],
        capsys,
    )
    assert (
        code == 2
        and f"GET {server.url}054_softball_google_16k.tgz: HTTP 404" in err
        and len(err.strip().splitlines()) == 1
    )


def test_an_unreachable_server_is_one_short_line_and_leaves_nothing_behind(tmp_path, capsys):
    import socket

    with socket.socket() as s:  # a loopback port nobody listens on
        s.bind(("127.0.0.1", 0))
        url = f"http://127.0.0.1:{s.getsockname()[1]}/"
    root = tmp_path / "new" / "ycb"
    code, out, err = _cli(["assets", "fetch", "--root", root, "--base-url", url, "--timeout", "5"], capsys)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and len(lines[0]) < 300, err
    assert lines[0].startswith("error: 27 of 27 classes not fetched: GET ") and "(and 26 more)" in lines[0]
    assert f"{url}002_master_chef_can_google_16k.tgz: cannot connect" in lines[0]
    assert out.count("failed (") == 1  # one class tried: the others wait for a server that answers
    assert not (tmp_path / "new").exists()  # the folders it made are gone again


@pytest.mark.parametrize(
    "extra, says",
    [
        (["--base-url", "file:///etc/"], "--base-url must be an http"),
        (["--classes", "unicorn"], "--classes: unknown object class 'unicorn'"),
        (["--classes", ","], "--classes names no class"),
        (["--root", "{file}"], "--root"),
        (["--sha256-file", "{missing}"], "--sha256-file"),
        (["--timeout", "0"], "--timeout"),
    ],
)
def test_bad_options_are_refused_before_anything_is_written(extra, says, tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    subs = {"{file}": tmp_path / "afile", "{missing}": tmp_path / "nope.txt"}
    args = ["assets", "fetch", "--root", tmp_path / "ycb", *[subs.get(a, a) for a in extra]]
    if "--root" in extra:
        args = ["assets", "fetch", *[subs.get(a, a) for a in extra]]
    code, _, err = _cli(args, capsys)
    assert code == 2 and err.startswith("error:") and says in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "ycb").exists()


def test_class_names_map_to_the_published_archive_names():
    assert archive_name(class_by_name("master_chef_can").folder) == "002_master_chef_can_google_16k.tgz"
