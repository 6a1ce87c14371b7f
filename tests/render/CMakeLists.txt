# render tests (issue 5)
