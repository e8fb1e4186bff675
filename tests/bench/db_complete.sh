# Sourced by tests/bench/pipeline.sh and scale.sh: the loss rule of a recorded run.
# shellcheck source=../support/answered.sh
. "$(dirname "${BASH_SOURCE[0]}")/../support/answered.sh"

# database_complete DB ESTIMATORS PUBLISHED [SOURCE_ID]: prints 1 when every sample (of SOURCE_ID,
# else of every source) is stored once and each of ESTIMATORS estimators answered every in-contact
# one in the database (an estimate or a skipped run: answered.sh), else 0 (nothing while the
# database cannot be read).
database_complete() {
  local source=1
  [ -z "${4:-}" ] || source="s.source_id = '$4'"
  sqlite3 "$1" "SELECT (SELECT count(*) = $3 AND count(DISTINCT seq) = $3 FROM samples s
      WHERE $source) AND
    (SELECT count(*) FROM
       (SELECT estimator_id FROM estimates UNION SELECT estimator_id FROM estimate_skips) x
     WHERE (SELECT count(*) FROM samples s WHERE $source AND s.in_contact
              AND $(answered_by x.estimator_id))
       = (SELECT count(*) FROM samples s WHERE $source AND s.in_contact)) = $2" 2>/dev/null
}

# rows_counted DB ESTIMATORS PUBLISHED: prints 1 once the database holds PUBLISHED samples and, per
# estimator, as many answers (estimate rows plus the samples of skip rows), else 0. Counts only:
# cheap enough to poll while the logger writes, where database_complete takes seconds on a 1 M
# sample run; a poll that sees 1 is then confirmed with database_complete.
rows_counted() {
  sqlite3 "$1" "SELECT (SELECT count(*) FROM samples) = $3 AND
    (SELECT count(*) FROM estimates) + (SELECT coalesce(sum(count), 0) FROM estimate_skips)
      >= $2 * $3" 2>/dev/null
}
