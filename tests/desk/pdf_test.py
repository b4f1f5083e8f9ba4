"""`riprap report DIR --pdf` (docs/report.md): DIR/report.pdf printed by headless Chromium,
checked with poppler-utils: A4 pages; every figure of report.html in it once, at its pixel size
(pdfimages lists an image once per page it is drawn on) with its caption on the same page
(a figure not split across pages: templates/report.css break-inside: avoid); a page count
between what the figures alone need and one page per figure plus the text; a browser that cannot be found is an error that leaves no report.pdf.
usage: pdf_test.py RIPRAP
"""
import html as htmllib
import math
import os
import re
import shutil
import struct
import sys

from desk_util import Scratch, check, init_run, must, run

riprap = sys.argv[1]
for tool in ("pdfinfo", "pdfimages", "pdftotext"):
    check(shutil.which(tool), "%s not found: scripts/setup installs poppler-utils" % tool)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path)
    return struct.unpack(">II", head[16:24])


with Scratch("pdf") as tmp:
    _, out = init_run(riprap, "point", tmp)
    # without a browser: an error, no file
    env = dict(os.environ, RIPRAP_CHROMIUM="/nonexistent/chromium")
    rc, _, err = run([riprap, "report", out, "--pdf"], env=env)
    check(rc != 0 and "Chromium" in err, "report --pdf without a browser: exit %d, %s" % (rc, err))
    check(not os.path.exists(os.path.join(out, "report.pdf")), "a failed print left report.pdf")

    must([riprap, "report", out, "--pdf"])
    pdf = os.path.join(out, "report.pdf")
    check(os.path.exists(pdf), "no report.pdf")
    info = must(["pdfinfo", pdf])
    pages = int(re.search(r"^Pages:\s+(\d+)", info, re.M).group(1))
    size = re.search(r"^Page size:\s+([\d.]+) x ([\d.]+) pts", info, re.M)
    w_pt, h_pt = float(size.group(1)), float(size.group(2))
    # A4 is 210 x 297 mm = 595.3 x 841.9 pt
    check(abs(w_pt - 595.3) < 2 and abs(h_pt - 841.9) < 2, "page size %s x %s pt is not A4" % (w_pt, h_pt))

    with open(os.path.join(out, "report.html")) as f:
        html = f.read()
    srcs = re.findall(r'<figure id="fig-[^"]+">\s*<img src="data:image/png;base64,[^"]*"', html)
    figures = sorted(re.findall(r'figures/([A-Za-z0-9_.-]+\.png)', html))
    figures = sorted(set(figures))
    check(len(srcs) >= 5 and len(figures) == len(srcs), "report.html: %d figures, %d files" % (
        len(srcs), len(figures)))
    want = sorted(png_size(os.path.join(out, "figures", f)) for f in figures)

    listing = must(["pdfimages", "-list", pdf]).splitlines()[2:]
    images = [l.split() for l in listing if l.strip()]
    got = sorted((int(i[3]), int(i[4])) for i in images if i[2] == "image")
    check(got == want, "images in the PDF %s, figures of the report %s (a figure missing, "
          "or split over two pages)" % (got, want))

    # A figure kept whole: its caption is on the page its image is drawn on (images are listed
    # in document order, as the figures are).
    def norm(t):
        return re.sub(r"\s+", " ", t).strip()
    captions = [norm(htmllib.unescape(re.sub(r"<[^>]+>", " ", c)))
                for c in re.findall(r"<figcaption>(.*?)</figcaption>", html, re.S)]
    check(len(captions) == len(want), "%d captions for %d figures" % (len(captions), len(want)))
    image_pages = [int(i[0]) for i in images if i[2] == "image"]
    for caption, page in zip(captions, image_pages):
        text = norm(must(["pdftotext", "-f", str(page), "-l", str(page), pdf, "-"]))
        start = " ".join(caption.split()[:4])
        check(start in text, "figure \"%s\" split: its image is on page %d, its caption is not"
              % (start, page))

    # The figures alone need sum(height at the printed width) / usable page height pages.
    usable_w, usable_h = 210 - 2 * 12, 297 - 2 * 14  # mm, templates/report.css @page
    fig_mm = sum(min(usable_w * h / w, 235) for w, h in want)
    low, high = math.ceil(fig_mm / usable_h), len(want) + 3
    check(low <= pages <= high, "%d pages; the content needs %d to %d" % (pages, low, high))
    print("ok: report.pdf A4, %d pages (content needs %d-%d), %d figures each once" % (
        pages, low, high, len(got)))
