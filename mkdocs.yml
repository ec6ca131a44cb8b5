site_name: motionstack
site_description: Robot motion planning — smooth, time-optimal, limit-respecting trajectories for industrial arms and wheeled mobile robots, verified before the robot moves.
repo_name: motionstack
strict: true
docs_dir: docs
site_dir: site

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

markdown_extensions:
  - admonition
  - attr_list
  - def_list
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences

hooks:
  - docs/hooks/cli_reference.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            docstring_section_style: table
            filters: public
            show_submodules: false
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            show_symbol_type_toc: true
            heading_level: 2
            members_order: source
            merge_init_into_class: true
            show_if_no_docstring: false
            show_signature_annotations: true
            separate_signature: true
            signature_crossrefs: false
            summary:
              attributes: true
              functions: true
              classes: true
              modules: false
            extensions:
              - docs/hooks/griffe_rst.py:ReSTisms

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - User guide:
      - Units, angles and conventions: guide/conventions.md
      - The API contract: guide/api-contract.md
      - Point-to-point motion: guide/point-to-point.md
      - Multi-point trajectories: guide/multi-point.md
      - Robots, kinematics, IK, dynamics: guide/robots.md
      - Cartesian motion: guide/cartesian.md
      - Robot programs (PDL2, AL): guide/programs.md
      - Dynamics in the timing: guide/dynamics.md
      - Obstacle-avoiding planning: guide/planning.md
      - Pose trajectories and polishing: guide/pose-optimization.md
      - Wheeled mobile robots: guide/mobile.md
      - Figures, report and exports: guide/outputs.md
      - Batches: guide/batch.md
      - Errors: guide/errors.md
  - How-to:
      - Bring your URDF: howto/bring-your-urdf.md
      - Retime a CSV of waypoints: howto/retime-a-csv.md
      - Plan around obstacles: howto/plan-around-obstacles.md
      - Run a robot program: howto/run-a-program.md
      - Export for ROS: howto/export-for-ros.md
  - File formats:
      - Overview: formats/index.md
      - Programs: formats/programs.md
      - Positions: formats/positions.md
      - Simulated I/O: formats/io.md
      - Scenes: formats/scenes.md
      - Limits: formats/limits.md
      - Batch jobs: formats/jobs.md
      - Samples: formats/samples.md
  - Reference:
      - Command line: reference/cli.md
      - Python API:
          - Overview: reference/api/index.md
          - motionstack (top level): reference/api/motionstack.md
          - spatial: reference/api/spatial.md
          - limits: reference/api/limits.md
          - timing: reference/api/timing.md
          - joint: reference/api/joint.md
          - robot: reference/api/robot.md
          - cartesian: reference/api/cartesian.md
          - dynamics: reference/api/dynamics.md
          - plan: reference/api/plan.md
          - mobile: reference/api/mobile.md
          - optimize: reference/api/optimize.md
          - program: reference/api/program.md
          - execute: reference/api/execute.md
          - io: reference/api/io.md
          - viz: reference/api/viz.md
          - batch: reference/api/batch.md
  - Theory:
      - Overview: theory/index.md
      - Point-to-point laws and scaling: theory/laws-and-scaling.md
      - Multi-point interpolation: theory/multi-point.md
      - Jerk-limited state-to-state motion: theory/state-to-state.md
      - Time-optimal path parameterisation: theory/time-optimal.md
      - Cartesian paths and orientation: theory/cartesian.md
      - Planning with obstacles: theory/planning.md
      - Wheeled mobile robots: theory/mobile.md
      - Pose ruled surfaces: theory/pose-ruled-surfaces.md
  - Bibliography: bibliography.md
  - Benchmarks: benchmarks.md
