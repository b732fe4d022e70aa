# escort-world arrives with the distributed runtime (issue 5).
