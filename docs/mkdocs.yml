# Built by `make docs` (docs/gen_reference.py first writes pages/reference/ and pages/packages/).
site_name: reentry
site_description: Conceptual design of reusable re-entry and hypersonic vehicles
docs_dir: pages
site_dir: ../build/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Packages:
      - geometry: packages/geometry.md
      - atmosphere: packages/atmosphere.md
      - planet: packages/planet.md
      - aero: packages/aero.md
      - trajectory: packages/trajectory.md
      - thermal: packages/thermal.md
      - mass: packages/mass.md
      - corridor: packages/corridor.md
      - guidance: packages/guidance.md
      - mdo: packages/mdo.md
  - Reference:
      - Case files: reference/case-file.md
      - Command line: reference/cli.md
