profile: phri_loopback
components:
  - name: a
    executable: phri
    argz: [topic, list]
