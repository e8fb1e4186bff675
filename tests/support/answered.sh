# Sourced by the test and benchmark scripts: what "a sample answered by an estimator" is in SQL,
# in one place for the scripts (as tests/blackbox/db_checks.cpp for the C++ tests). An estimator
# answers a sample with an estimate row of its seq or, out of contact, with a skip row
# (estimate_skips: first_seq, count) whose run covers it.

# answered_by ESTIMATOR: a condition on the samples row aliased s. ESTIMATOR is an SQL
# expression of the estimator id: a quoted literal ("'ukf'") or a column of the outer query.
answered_by() {
  printf '%s' "(EXISTS (SELECT 1 FROM estimates e WHERE e.estimator_id = $1
    AND e.source_id = s.source_id AND e.epoch = s.epoch AND e.seq = s.seq)
  OR EXISTS (SELECT 1 FROM estimate_skips k WHERE k.estimator_id = $1
    AND k.source_id = s.source_id AND k.epoch = s.epoch
    AND k.first_seq <= s.seq AND s.seq < k.first_seq + k.count))"
}

# answered_count ESTIMATOR SOURCE: an expression for the samples of SOURCE the estimator answered
# (its estimate rows plus the samples of its skip rows).
answered_count() {
  printf '%s' "((SELECT count(*) FROM estimates WHERE estimator_id = '$1' AND source_id = '$2')
  + (SELECT coalesce(sum(count), 0) FROM estimate_skips
     WHERE estimator_id = '$1' AND source_id = '$2'))"
}
