#!/usr/bin/env python3
"""Writes one benchmark's table into bench/README.md between <!-- NAME:begin --> and
<!-- NAME:end -->, adding the section (with its title and text) when it is not there yet.
usage: update_table.py NAME HEADER_ROW ROWS_FILE [SECTION_TITLE SECTION_TEXT]
HEADER_ROW: the column names separated by '|'; ROWS_FILE: Markdown rows, one per line."""
import re
import sys

name, header, rows_file = sys.argv[1:4]
title, text = (sys.argv[4], sys.argv[5]) if len(sys.argv) > 5 else ("", "")
cols = [c.strip() for c in header.split("|")]
head = "| " + " | ".join(cols) + " |\n|" + " --- |" * len(cols) + "\n"
rows = open(rows_file).read().strip()
p = "bench/README.md"
s = open(p).read()
begin, end = "<!-- %s:begin -->" % name, "<!-- %s:end -->" % name
if begin not in s:
    s += "\n## %s\n%s\n\n%s\n%s\n" % (title, text, begin, end)
s = re.sub("(%s\n).*?(%s)" % (re.escape(begin), re.escape(end)),
           lambda m: m.group(1) + head + rows + "\n" + m.group(2), s, flags=re.S)
open(p, "w").write(s)
print(head + rows)
