# aar_sim batch: turbulence Monte Carlo over two drogue masses and eight seeds (16 runs), in the
# scenario of config/scenarios/turbulence.yaml (which turns moderate turbulence on). Every run
# with one drogue mass steps against one shared model; the seed only draws the gusts.
# Format: docs/batch_format.md. Run:
#   aar_sim batch --config config/c130_gripen.yaml --batch config/batches/turbulence_seeds.yaml \
#     --out /tmp/seeds --plot
scenarios:
  - ../scenarios/turbulence.yaml
grid:
  - key: drogue.mass_kg
    values: [29.5, 35.0]
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
