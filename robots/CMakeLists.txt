# escort-convoy and escort-scout arrive with the distributed runtime (issue 5).
