# A launch file whose executable does not exist: grindid-launch must refuse to start.
processes:
  - name: ghost
    executable: grindid-no-such-program
    role: source
