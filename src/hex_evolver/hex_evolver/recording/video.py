"""Frames to an animated GIF (Pillow) or an MP4 (an ffmpeg executable), with a caption per frame."""
from __future__ import annotations

import itertools
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from hex_common.paths import check_output_file

FORMATS = (".gif", ".mp4")


class VideoError(ValueError):
    """A video cannot be written as asked; the message says why and what to do instead."""


def ffmpeg_executable() -> str | None:
    """ffmpeg on PATH, else the one the imageio-ffmpeg wheel ships (if installed), else None."""
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg
    except ImportError:
        return None
    return imageio_ffmpeg.get_ffmpeg_exe()


def check_output(path: str | Path) -> Path:
    """The output path if its format can be written here; VideoError naming the fix otherwise."""
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise VideoError(f"cannot write {path}: the video format is chosen by the suffix, one of {', '.join(FORMATS)}")
    if path.suffix.lower() == ".mp4" and ffmpeg_executable() is None:
        raise VideoError(f"writing {path} needs an ffmpeg executable: install ffmpeg (apt-get install ffmpeg) or "
                         f"the imageio-ffmpeg wheel (pip install imageio-ffmpeg), or write a .gif instead")
    try:
        return check_output_file(path, "--out")
    except ValueError as err:
        raise VideoError(str(err)) from None


def caption(frame: np.ndarray, text: str) -> np.ndarray:
    """The frame with `text` in its top left corner on a dark band."""
    from PIL import Image, ImageDraw

    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image)
    box = draw.textbbox((6, 4), text)
    draw.rectangle((0, 0, box[2] + 6, box[3] + 4), fill=(20, 20, 20))
    draw.text((6, 4), text, fill=(255, 255, 255))
    return np.asarray(image)


def write_video(path: str | Path, frames, fps: float) -> int:
    """Write RGB uint8 frames (an iterable, consumed once) to `path`; returns the frame count."""
    path = check_output(path)
    if not fps > 0:
        raise VideoError(f"fps must be positive, got {fps}")
    tmp = path.with_name(path.name + ".part" + path.suffix)
    try:
        count = _write_gif(tmp, frames, fps) if path.suffix.lower() == ".gif" else _write_mp4(tmp, frames, fps)
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)
    return count


def _write_gif(path: Path, frames, fps: float) -> int:
    from PIL import Image

    images = [Image.fromarray(f).quantize(colors=128, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
              for f in frames]
    if not images:
        raise VideoError("no frames to write")
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:], duration=round(1000 / fps),
                   loop=0, optimize=False, disposal=1)
    return len(images)


def _write_mp4(path: Path, frames, fps: float) -> int:
    iterator = iter(frames)
    first = next(iterator, None)
    if first is None:
        raise VideoError("no frames to write")
    h, w, _ = first.shape
    command = [ffmpeg_executable(), "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", "-an", "-vcodec", "libx264", "-pix_fmt", "yuv420p",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", str(path)]
    with tempfile.TemporaryFile() as log:
        proc = subprocess.Popen(command, stdin=subprocess.PIPE, stderr=log)
        count = 0
        try:
            for frame in itertools.chain([first], iterator):
                proc.stdin.write(np.ascontiguousarray(frame).tobytes())
                count += 1
        except BrokenPipeError:
            pass  # ffmpeg stopped reading: its exit code and message say why
        finally:
            try:
                proc.stdin.close()
            except BrokenPipeError:
                pass
            code = proc.wait()
        if code != 0:
            log.seek(0)
            raise VideoError(f"ffmpeg failed writing {path} (exit code {code}): "
                             f"{log.read().decode(errors='replace').strip()}")
    return count
