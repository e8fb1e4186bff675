# Sourced by tests/bench/pipeline.sh and scale.sh: the loss rule of a recorded run.
# database_complete DB ESTIMATORS PUBLISHED [SOURCE_ID]: prints 1 when every sample (of SOURCE_ID,
# else of every source) is stored once and each of ESTIMATORS estimators answered every in-contact
# one in the database, else 0 (nothing while the database cannot be read).
database_complete() {
  local source=1
  [ -z "${4:-}" ] || source="source_id = '$4'"
  sqlite3 "$1" "WITH s AS (SELECT * FROM samples WHERE $source)
    SELECT (SELECT count(*) = $3 AND count(DISTINCT seq) = $3 FROM s) AND
    (SELECT count(*) FROM (SELECT e.estimator_id, count(*) AS n FROM estimates e JOIN s
       USING(source_id, epoch, seq) WHERE s.in_contact GROUP BY e.estimator_id)
     WHERE n = (SELECT count(*) FROM s WHERE in_contact)) = $2" 2>/dev/null
}
