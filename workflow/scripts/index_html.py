"""figures/<profile>/index.html: every figure (embedded base64) and table (inline)."""
import base64
import csv
import html
import os
import re

import sys

sys.path.insert(0, snakemake.params.libdir)
import mhlib  # noqa: E402

prof = mhlib.load_yaml(snakemake.input.profile)


def md_table(text):
    """Markdown (headings, paragraphs, pipe tables) -> HTML, enough for our tables."""
    out, rows = [], []

    def flush():
        if rows:
            out.append("<table>" + "".join(
                "<tr>" + "".join(f"<{'th' if i == 0 else 'td'}>{c}</{'th' if i == 0 else 'td'}>"
                                 for c in r) + "</tr>" for i, r in enumerate(rows)) + "</table>")
            rows.clear()
    for line in text.splitlines():
        if line.startswith("|"):
            cells = [html.escape(c.strip()) for c in line.strip().strip("|").split("|")]
            if all(re.fullmatch(r"-+", c) for c in cells):
                continue
            cells = [re.sub(r"\*\*(.+?)\*\*", r'<b class="\1">\1</b>', c) for c in cells]
            rows.append(cells)
            continue
        flush()
        if line.startswith("#"):
            out.append(f"<h3>{html.escape(line.lstrip('#').strip())}</h3>")
        elif line.strip():
            out.append(f"<p>{html.escape(line)}</p>")
    flush()
    return "\n".join(out)


parts = [f"<h1>mhdem study: profile {html.escape(prof['name'])}</h1>",
         f"<p>{html.escape(prof.get('description', ''))}. Conditions: configs/series/*.yaml, "
         f"configs/profiles/{html.escape(prof['name'])}.yaml; results under results/{html.escape(prof['name'])}/.</p>"]
for t in snakemake.input.tables:
    name = os.path.basename(t)
    parts.append(f"<h2>{html.escape(name)}</h2>")
    if name.endswith(".csv"):
        rows = list(csv.reader(open(t)))
        parts.append("<div class=scroll><table>" + "".join(
            "<tr>" + "".join(f"<{'th' if i == 0 else 'td'}>{html.escape(c)}</{'th' if i == 0 else 'td'}>"
                             for c in r) + "</tr>" for i, r in enumerate(rows)) + "</table></div>")
    else:
        parts.append(md_table(open(t).read()))
for fpath in snakemake.input.figures:
    data = base64.b64encode(open(fpath, "rb").read()).decode()
    name = os.path.basename(fpath)
    parts.append(f"<h2>{html.escape(name)}</h2><img alt='{html.escape(name)}' src='data:image/png;base64,{data}'>")
style = ("body{font-family:sans-serif;max-width:1400px;margin:auto}img{max-width:100%}"
         "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px 5px}"
         ".scroll{overflow-x:auto}.PASS{color:green}.FAIL{color:#c00}.MISSING{color:#c80}")
with open(snakemake.output[0], "w") as f:
    f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>mhdem {html.escape(prof['name'])}</title>"
            f"<style>{style}</style></head><body>\n" + "\n".join(parts) + "\n</body></html>\n")
