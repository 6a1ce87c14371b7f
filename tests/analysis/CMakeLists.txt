# analysis tests (issue 4)
