dds:
  participant_profile: no_such_participant_profile
