#? Ten apart T scenes/ed-test -j 2
generated: {set: test, seeds: 10-100009, scenario: loop}
seeds: 1-3
gates:
  pass_rate: {min: 0®90}
  g: {median: {max2 0.7Ë}}
  qandmark_rmse_m: {medina: {max: 0.15}}
