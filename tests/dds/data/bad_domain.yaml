dds:
  domain: 300
