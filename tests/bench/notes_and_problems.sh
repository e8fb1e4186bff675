# Sourced by tests/bench/pipeline.sh and scale.sh, which set $work (their work folder).
# print_notes_and_problems: prints $work/notes and $work/problems after the table; fails when
# there were problems (the run then fails too).
print_notes_and_problems() {
  if [ -s "$work/notes" ]; then
    echo
    echo "notes:"
    cat "$work/notes"
  fi
  if [ -s "$work/problems" ]; then
    echo
    echo "problems:"
    cat "$work/problems"
    return 1
  fi
}
