# Workflow defaults; override with --config key=value.
profile: smoke        # configs/profiles/<profile>.yaml: smoke (CI, minutes) or paper (the study)
build_dir: ""         # folder with bin/mhdem (and bin/mhdem-material, -validate, -render);
                      # empty: $MHDEM_BUILD_DIR, else build/
series: [T01, T02, T03, sand]   # configs/series/<name>.yaml
