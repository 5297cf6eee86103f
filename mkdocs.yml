# `make site`: the spec as an offline static site, each section with its vectors inline
# (docs/site/hooks.py). Open build/site/index.html; link sections as clip.html#lb-rule.
site_name: cgspec
site_description: A language-neutral reference specification and conformance suite for 2D clipping, bump and texture mapping, PPM
docs_dir: spec
site_dir: build/site
use_directory_urls: false        # plain clip.html#lb-rule files: work from file:// and any static host
theme:
  name: mkdocs                   # its assets ship with mkdocs: nothing is fetched at view time
  highlightjs: false
  navigation_depth: 2
plugins: []                      # no search: its index is fetched by XHR, which file:// pages may not do
exclude_docs: |
  releases/
  schema/
  ops/
  *.json
markdown_extensions:
  - tables
  - fenced_code
  - toc
  - mdx_truly_sane_lists         # the spec's nested lists are indented by 2, as CommonMark allows
hooks:
  - docs/site/hooks.py
extra_css:
  - cgspec-site.css
nav:
  - Home: index.md
  - Numerics: numerics.md
  - Protocol: protocol.md
  - Vector files: cases.md
  - Clipping: clip.md
  - Bump mapping: bump.md
  - Texture mapping: texture.md
  - PPM: ppm.md
  - Grading: grading.md
