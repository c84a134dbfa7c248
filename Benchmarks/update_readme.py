"""Copies the latest tables of Benchmarks/results/*.md into Benchmarks/README.md, between the
`<!-- results -->` and `<!-- /results -->` markers, so the README shows what was last measured.

    /usr/bin/python3 Benchmarks/update_readme.py
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402

ORDER = ("surface_quality", "volume_speed", "quality_vs_peers", "solver_accuracy")


def main():
    parts = []
    for name in ORDER:
        path = os.path.join(bl.RESULTS, name + ".md")
        if os.path.exists(path):
            text = open(path).read().strip()
            # titles under "## Latest results" (###), table captions below them (####), and
            # image links relative to the README
            text = re.sub(r"^(#+) ", lambda m: "### " if len(m.group(1)) == 1 else "#### ",
                          text, flags=re.M).replace("](s_histograms.png)", "](results/s_histograms.png)")
            parts.append(text)
    readme = os.path.join(bl.BENCH_DIR, "README.md")
    content = open(readme).read()
    start, end = "<!-- results -->", "<!-- /results -->"
    head, rest = content.split(start, 1)
    tail = rest.split(end, 1)[1]
    with open(readme, "w") as f:
        f.write(head + start + "\n\n" + "\n\n".join(parts) + "\n\n" + end + tail)
    print("updated " + readme)


if __name__ == "__main__":
    main()
