# expect: file is empty
# Only comments: YAML reads this as an empty document.
