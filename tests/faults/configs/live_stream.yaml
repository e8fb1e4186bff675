# The live source of the acquisition kill test (--source stream --input -, fed by the test): a
# progress line every 0.2 s, so the log of a SIGKILLed acquisition says how many samples it had
# published until at most 0.2 s before its death.
service:
  progress_period_s: 0.2
  ack_timeout_s: 2.0
